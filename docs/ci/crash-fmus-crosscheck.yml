# Example GitHub Actions workflow for users of the crash FMUs: installs the crashsim-fmpy wheel
# (the FMUs, their FMI cross-check references, the SSP system, the FMPy master and crashsim) into
# a fresh venv and checks that the FMUs still give our answers on this machine.
# Copy it to .github/workflows/ and set CRASHSIM_WHEEL to the wheel (a path in your repository or
# a URL). tests/test_wheel.py runs these `run:` steps, in this order, with the wheel of dist/.
name: crash FMUs cross-check

on:
  push:
  pull_request:
  workflow_dispatch:

jobs:
  crosscheck:
    runs-on: ubuntu-22.04
    env:
      CRASHSIM_WHEEL: vendor/crashsim_fmpy-0.1.0-py3-none-manylinux2014_x86_64.manylinux_2_17_x86_64.whl
    steps:
      - uses: actions/checkout@v4
      - uses: actions/setup-python@v5
        with:
          python-version: "3.11"
      - name: Install the crash FMUs into a fresh venv
        run: |
          python -m venv "$RUNNER_TEMP/crashsim"
          "$RUNNER_TEMP/crashsim/bin/python" -m pip install --quiet "$CRASHSIM_WHEEL"
          "$RUNNER_TEMP/crashsim/bin/python" -c "import crashsim_fmpy as c; print('FMUs:', c.fmus(), 'SSP:', c.ssp_path())"
      - name: Cross-check every FMU against its reference results (FMPy)
        run: |
          "$RUNNER_TEMP/crashsim/bin/crashsim-fmpy-crosscheck"
      - name: The validation run with both masters gives the same CSV
        run: |
          "$RUNNER_TEMP/crashsim/bin/crashsim-fmpy" --only validation --out results-fmpy
          ssp=$("$RUNNER_TEMP/crashsim/bin/python" -c "import crashsim_fmpy; print(crashsim_fmpy.ssp_path())")
          "$RUNNER_TEMP/crashsim/bin/crashsim" study --ssp "$ssp" --only validation --out results-rust
          cmp results-fmpy/validation.csv results-rust/validation.csv
