"""Results as data, for comparison scripts: the exports of ``datcom_py.export``
(long and wide records, CSV, JSON, pandas, xarray) under their former home.

Long format, one record per printed cell of the result pages, keys
``COLUMNS``: ``case, caseid, configuration, page, mach, altitude, block,
row_key, row, coefficient, value, flag, text, precision``; ``row`` is the
row key's value (alpha or deflection, the same from the engine and from a
report), ``configuration`` the engine's name of it (``WING-BODY`` for the
printed ``WING-BODY CONFIGURATION``), ``value`` a float or None and ``flag`` one of VALUE, BLANK, NDM,
NA, OVERFLOW, NAN. The JSON schema and the wide layout are documented in
``datcom_py.export``. pandas is imported only by ``to_dataframe``.
"""

from __future__ import annotations

from datcom_py.export import (COLUMNS, RESULT_KINDS, ROW_KEY, SCHEMA_VERSION, WideTable,
                              configuration_key, from_json, precision, records, to_csv,
                              to_dataframe, to_json, to_wide_csv, to_xarray, wide_tables)

__all__ = ["COLUMNS", "RESULT_KINDS", "ROW_KEY", "SCHEMA_VERSION", "WideTable",
           "configuration_key", "from_json", "precision", "records", "to_csv", "to_dataframe",
           "to_json", "to_wide_csv", "to_xarray", "wide_tables"]
