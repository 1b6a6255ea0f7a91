#!/usr/bin/env bash
# run_pytest.sh PYTHON PYTHONPATH_DIR TEST_FILE: runs one pytest file with the built module;
# exit 77 (skipped) when the module was not built, pytest is not installed or a test in the file
# was skipped and none failed.
set -u
py="$1" dir="$2" file="$3"
if [ -z "$py" ] || ! compgen -G "$dir/stringnet/_stringnet*.so" >/dev/null; then
  echo "skipped: the Python module is not built (STRINGNET_PYTHON=OFF or pybind11 missing)"
  exit 77
fi
if ! "$py" -c "import pytest" 2>/dev/null; then
  echo "skipped: pytest is not installed for $py (Debian python3-pytest)"
  exit 77
fi
# Tests skipped inside the file (no OSMesa, no matplotlib: pytest.skip, skipif) make it exit 77
# too when none failed (conftest.py pytest_sessionfinish).
PYTHONPATH="$dir" STRINGNET_SKIP_RETURN_CODE=77 \
  exec "$py" -m pytest -q -rs -p no:cacheprovider "$file"
