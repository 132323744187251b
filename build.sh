#!/usr/bin/env bash
# The project's entry point. Installs what is missing (idempotently), builds, packages, tests.
#
#   ./build.sh          install prerequisites, build the FMUs in release mode (GLIBC 2.17),
#                       package dist/*.fmu and their FMI 3.0 editions dist/fmi3/*.fmu,
#                       validate each with fmpy, write the cross-check
#                       references dist/<id>_ref.csv, ... and build the wheel dist/crashsim_fmpy-*.whl
#   ./build.sh test     all of the above, then every test: cargo fmt/clippy/test and the fmpy tests
#   ./build.sh run      only what the paper's study needs (the three FMUs, dist/crash.ssp, the
#                       master), then the study: results/*.csv, summary.json, summary.md and
#                       the figures in results/figures/ (no crash.fmu, FMI 3.0 editions,
#                       fixtures, references or wheel, which the tests and the package need)
set -euo pipefail
cd "$(dirname "$0")"
ROOT=$(pwd)
VENV="${VENV:-$ROOT/.venv}"   # a venv set in the environment is used instead (and made if missing)
PY="$VENV/bin/python"
PYISOMME_VENV="${PYISOMME_VENV:-$ROOT/.venv-pyisomme}"   # pyisomme's own venv (tests only)

log() { printf '\n==> %s\n' "$*"; }

MODE="${1:-build}"
case "$MODE" in
    build | test | run) ;;
    *) echo "usage: ./build.sh [build|test|run]" >&2; exit 2 ;;
esac

# The FMUs: fmus.txt, one modelIdentifier a line (`#` comments); FMU <id> is the crate fmu-<id>/
# with library <id>, packaged as dist/<id>.fmu.
mapfile -t FMUS < <(sed -e 's/#.*//' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' -e '/^$/d' fmus.txt)
((${#FMUS[@]})) || { echo "fmus.txt lists no FMU" >&2; exit 1; }
for id in "${FMUS[@]}"; do
    [[ $id =~ ^[a-z][a-z0-9_]*$ ]] || { echo "fmus.txt: \"$id\" is not a valid FMU name" >&2; exit 1; }
done
# The system FMUs: systems.txt (same format), each the crate fmu-<id>/ holding the study's system
# (see package_system).
mapfile -t SYSTEMS < <(sed -e 's/#.*//' -e 's/^[[:space:]]*//' -e 's/[[:space:]]*$//' -e '/^$/d' systems.txt)
for id in "${SYSTEMS[@]}"; do
    [[ $id =~ ^[a-z][a-z0-9_]*$ ]] || { echo "systems.txt: \"$id\" is not a valid FMU name" >&2; exit 1; }
done

# The shipped binaries (the FMUs' libraries, the crashsim in the wheel) link against GLIBC 2.17
# (RHEL/CentOS 7 and later, manylinux2014) through cargo-zigbuild and zig, both from PyPI
# (tools/run-requirements.txt, in the venv). Their output is in target/.../$ZIG_TRIPLE/release/.
ZIG_TRIPLE=x86_64-unknown-linux-gnu
ZIG_TARGET=$ZIG_TRIPLE.2.17
export PATH="$VENV/bin:$PATH"   # cargo-zigbuild, zig (python -m ziglang), maturin

# Windows: every FMU also holds binaries/win64/<id>.dll, built for x86_64-pc-windows-gnu in a
# Debian trixie chroot (tools/windows/: setup.sh makes it, build.sh builds in it; output in
# target/win/$WIN_TRIPLE/release/).
. tools/windows/env.sh
declare -A WIN_DLLS=()   # modelIdentifier -> the DLL stage_fmu packages as binaries/win64/<id>.dll

# cargo on the FMU crates with their `export` feature, in a target folder of their own (so that
# the workspace build, where the feature is off, never overwrites the packaged libraries).
# `fmu_cargo build` links for GLIBC 2.17 (cargo zigbuild): target/fmu/$ZIG_TRIPLE/release/lib<id>.so.
fmu_cargo() {
    local cmd=$1; shift
    local pkgs=() feats=() target=()
    for id in "${FMUS[@]}"; do pkgs+=(-p "fmu-$id"); feats+=("fmu-$id/export"); done
    if [[ $cmd == build ]]; then cmd=zigbuild; target=(--target "$ZIG_TARGET"); fi
    CARGO_TARGET_DIR="$ROOT/target/fmu" cargo "$cmd" --release --locked "${target[@]}" "${pkgs[@]}" \
        --features "$(IFS=,; echo "${feats[*]}")" "$@"
}

install_system_packages() {
    # Debian packages: libclang for bindgen (fmi-sys, the master's FMI bindings), a C toolchain.
    local missing=()
    for pkg in libclang-dev clang pkg-config; do
        dpkg -s "$pkg" >/dev/null 2>&1 || missing+=("$pkg")
    done
    if ((${#missing[@]})); then
        log "installing Debian packages: ${missing[*]}"
        local sudo=""
        [[ $(id -u) -ne 0 ]] && sudo="sudo"
        $sudo apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
    fi
    command -v cargo >/dev/null || { echo "cargo not found: install Rust (rustup) first" >&2; exit 1; }
}

# pip_install NAME IMPORTS FILE...: installs the requirement files into the venv, unless the same
# files were installed last time (a stamp $VENV/.NAME.installed) and IMPORTS import.
pip_install() {
    local stamp="$VENV/.$1.installed" imports=$2; shift 2
    if ! "$PY" -c "import $imports" >/dev/null 2>&1 || ! cat "$@" | cmp -s - "$stamp"; then
        log "installing Python packages ($*)"
        local args=()
        for f in "$@"; do args+=(-r "$f"); done
        "$PY" -m pip install -q --disable-pip-version-check "${args[@]}"
        cat "$@" > "$stamp"
    fi
}

install_python_packages() {
    if [[ ! -x "$PY" ]]; then
        log "creating Python venv in $VENV"
        python3 -m venv "$VENV"
    fi
    # What the study needs (fmpy validate, the figures, cargo-zigbuild and zig for GLIBC 2.17
    # linking): tools/run-requirements.txt; the tests and the wheel add tests/requirements.txt
    # (pytest, Dask, pyarrow) and tools/build-requirements.txt (maturin).
    if [[ $MODE == run ]]; then
        pip_install run-requirements "fmpy, numpy, matplotlib" tools/run-requirements.txt
    else
        pip_install requirements "fmpy, numpy, matplotlib, pytest, dask" \
            tools/run-requirements.txt tests/requirements.txt tools/build-requirements.txt
    fi
    # pyisomme for tests/test_criteria.py, in a venv of its own: it pins numpy ~= 1.26 and
    # matplotlib ~= 3.7, which the venv above cannot hold (tests/requirements-pyisomme.txt).
    # Only the tests use it.
    if [[ $MODE != run ]] && ! cmp -s tests/requirements-pyisomme.txt "$PYISOMME_VENV/.requirements.installed"; then
        log "installing pyisomme in $PYISOMME_VENV (tests/requirements-pyisomme.txt)"
        [[ -x "$PYISOMME_VENV/bin/python" ]] || python3 -m venv "$PYISOMME_VENV"
        "$PYISOMME_VENV/bin/python" -m pip install -q --disable-pip-version-check \
            -r tests/requirements-pyisomme.txt
        cp tests/requirements-pyisomme.txt "$PYISOMME_VENV/.requirements.installed"
    fi
}

# The master (target/release/crashsim) builds in the background from the start, while the Python
# packages install and the FMUs build (a target folder of its own, so the two cargo runs do not
# wait for each other); its output goes to target/master-build.log.
MASTER_PID=""
start_master_build() {
    log "building the master (release) in the background: target/master-build.log"
    mkdir -p target
    cargo build --release --locked -p crashsim >target/master-build.log 2>&1 &
    MASTER_PID=$!
}

# The Windows toolchain (tools/windows/setup.sh: the Debian trixie chroot, the vendored crates) is
# made in the background from the start too, beside the master's build and the Python packages
# (most of its first run is downloading); build_windows waits for it. Not for `./build.sh run`,
# whose FMUs hold linux64 only. In a session of its own (setsid), so that the EXIT trap stops
# debootstrap and apt with it.
WIN_SETUP_PID=""
start_windows_setup() {
    [[ $MODE == run ]] && return
    log "making the Windows toolchain in the background: target/win-setup.log"
    mkdir -p target
    setsid tools/windows/setup.sh >target/win-setup.log 2>&1 &
    WIN_SETUP_PID=$!
}

wait_windows_setup() {
    wait_for "$WIN_SETUP_PID" target/win-setup.log "making the Windows toolchain"
    WIN_SETUP_PID=""
}

# A build that stops early stops what it started in the background.
stop_background() {
    [[ -n $MASTER_PID ]] && kill "$MASTER_PID" 2>/dev/null
    [[ -n $WIN_SETUP_PID ]] && kill -- "-$WIN_SETUP_PID" 2>/dev/null
    return 0
}
trap stop_background EXIT

# wait_for PID LOG WHAT: waits for the background job PID; if it failed, shows its LOG and stops.
wait_for() {
    if ! wait "$1"; then
        cat "$2" >&2
        echo "$3 failed ($2)" >&2
        exit 1
    fi
}

wait_master_build() {
    wait_for "$MASTER_PID" target/master-build.log "building the master"
    MASTER_PID=""
    log "the master is built: $(tail -n 1 target/master-build.log | sed 's/^ *//')"
}

# The test fixtures (package_fixtures): crate, library (modelIdentifier), the example that writes
# its modelDescription.xml.
FIXTURES=(fixture-pi-controller:pi_controller:write-md
    fixture-pi-controller-broken:pi_controller_broken:write-md-broken
    fixture-pi-controller-segv:pi_controller_segv:write-md-segv)

# build_windows: every DLL for Windows (tools/windows/build.sh), registered in WIN_DLLS for
# stage_fmu. Two cargo runs in one target folder, which share the standard library built once:
# the FMUs of fmus.txt and the fixtures together (each crate with its `export` feature; none
# depends on another), then each system FMU of systems.txt alone (it links the models as rlibs,
# which must not get their `export` feature: see package_system).
build_windows() {
    wait_windows_setup
    log "building the FMUs and the test fixtures for Windows (release, exported fmi2* symbols, in $WIN_OUT)"
    local pkgs=() f pkg id
    for id in "${FMUS[@]}"; do pkgs+=("fmu-$id"); WIN_DLLS[$id]="$WIN_OUT/$id.dll"; done
    for f in "${FIXTURES[@]}"; do
        IFS=: read -r pkg id _ <<<"$f"
        pkgs+=("$pkg"); WIN_DLLS[$id]="$WIN_OUT/$id.dll"
    done
    tools/windows/build.sh "${pkgs[@]}"
    for id in "${SYSTEMS[@]}"; do
        log "building fmu-$id for Windows (release, in $WIN_OUT)"
        tools/windows/build.sh "fmu-$id"
        WIN_DLLS[$id]="$WIN_OUT/$id.dll"
    done
}

build() {
    # Each FMU's artefacts example (its documentation/, stage_fmu) builds in the same cargo run
    # as the libraries, on their compiled dependencies.
    log "building FMUs (release, exported fmi2* symbols, GLIBC 2.17, in target/fmu/$ZIG_TRIPLE)"
    local examples=()
    for id in "${FMUS[@]}"; do examples+=(--example "$id-artefacts"); done
    fmu_cargo build --lib "${examples[@]}"
    if [[ $MODE != run ]]; then build_windows; fi
    wait_master_build
    # The staleness check of the generated files is for a changed tree (build, test); the study
    # runs the committed ones.
    [[ $MODE == run ]] && return
    log "checking the generated files (modelDescription.xml, variables.md of each FMU, README, SSP)"
    cargo run --release --locked -q -p fmu-tools --bin gen-model-descriptions -- --check
}

# zip_folder DIR OUT: zips the content of DIR (sorted, deflated) into OUT, atomically.
zip_folder() {
    (cd "$1" && "$PY" - "$2" <<'PYEOF'
import os, sys, zipfile
out = sys.argv[1]
with zipfile.ZipFile(out + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
    for base, dirs, files in os.walk("."):
        dirs.sort()
        for f in sorted(files):
            p = os.path.join(base, f)[2:]
            z.write(p, p)
os.replace(out + ".tmp", out)
PYEOF
    )
}

# stage_fmu ID: target/fmu-stage/ID with what every FMU of crate fmu-ID holds: its
# modelDescription.xml, binaries/linux64/ID.so (GLIBC 2.17), binaries/win64/ID.dll (where
# built: WIN_DLLS), documentation/ (variables.md, index.html from the variable table and the
# READMEs per FMI 2.0 section 2.3, with the platforms of binaries/, LICENSE.txt).
stage_fmu() {
    local id=$1 stage="target/fmu-stage/$1"
    rm -rf "$stage"
    mkdir -p "$stage/binaries/linux64" "$stage/documentation"
    cp "fmu-$id/modelDescription.xml" "$stage/modelDescription.xml"
    cp "target/fmu/$ZIG_TRIPLE/release/lib$id.so" "$stage/binaries/linux64/$id.so"
    stage_win64 "$stage" "$id"
    cp "fmu-$id/variables.md" "$stage/documentation/variables.md"
    "target/fmu/$ZIG_TRIPLE/release/examples/$id-artefacts" \
        --documentation "$stage/documentation" >/dev/null
    cat LICENSE LICENSE-MIT > "$stage/documentation/LICENSE.txt"
}

# stage_win64 STAGE ID: STAGE/binaries/win64/ID.dll, if a Windows DLL of ID was built.
stage_win64() {
    local stage=$1 id=$2
    [[ -n ${WIN_DLLS[$id]:-} ]] || return 0
    mkdir -p "$stage/binaries/win64"
    cp "${WIN_DLLS[$id]}" "$stage/binaries/win64/$id.dll"
}

package() {
    mkdir -p dist
    for id in "${FMUS[@]}"; do
        stage_fmu "$id"
        zip_folder "target/fmu-stage/$id" "$ROOT/dist/$id.fmu"
        echo "packaged dist/$id.fmu"
    done
}

# stage_fmi3 ID: target/fmu-stage/fmi3/ID, the FMI 3.0 edition of FMU ID: the same library as
# the FMI 2.0 edition (it exports both the fmi2* and the fmi3* functions) in FMI 3.0's platform
# folders, binaries/x86_64-linux/ID.so and binaries/x86_64-windows/ID.dll (where built:
# WIN_DLLS), the FMI 3.0 modelDescription.xml (fmu-ID/fmi3/, generated from the same variable
# table), and documentation/ of that edition.
stage_fmi3() {
    local id=$1 stage="target/fmu-stage/fmi3/$1"
    rm -rf "$stage"
    mkdir -p "$stage/binaries/x86_64-linux" "$stage/documentation"
    cp "fmu-$id/fmi3/modelDescription.xml" "$stage/modelDescription.xml"
    cp "target/fmu/$ZIG_TRIPLE/release/lib$id.so" "$stage/binaries/x86_64-linux/$id.so"
    if [[ -n ${WIN_DLLS[$id]:-} ]]; then
        mkdir -p "$stage/binaries/x86_64-windows"
        cp "${WIN_DLLS[$id]}" "$stage/binaries/x86_64-windows/$id.dll"
    fi
    cp "fmu-$id/variables.md" "$stage/documentation/variables.md"
    "target/fmu/$ZIG_TRIPLE/release/examples/$id-artefacts" \
        --documentation "$stage/documentation" --fmi3 >/dev/null
    cat LICENSE LICENSE-MIT > "$stage/documentation/LICENSE.txt"
}

# dist/fmi3/ID.fmu, the FMI 3.0 edition of each FMU of fmus.txt (not for `./build.sh run`: the
# study runs the FMI 2.0 editions).
package_fmi3() {
    mkdir -p dist/fmi3
    for id in "${FMUS[@]}"; do
        stage_fmi3 "$id"
        zip_folder "target/fmu-stage/fmi3/$id" "$ROOT/dist/fmi3/$id.fmu"
        echo "packaged dist/fmi3/$id.fmu"
    done
}

# package_ssp [fmi3]: dist/crash.ssp, the SSD, its parameter sets and the study's three FMUs
# under resources/; with `fmi3`, dist/fmi3/crash.ssp, the same system of their FMI 3.0 editions
# (dist/fmi3/<id>.fmu).
package_ssp() {
    local edition=${1:-}
    "$PY" - "$ROOT" "$edition" <<'PYEOF'
import os, sys, zipfile
root, edition = sys.argv[1], sys.argv[2]
dist = os.path.join(root, "dist", edition)
out = os.path.join(dist, "crash.ssp")
with zipfile.ZipFile(out + ".tmp", "w", zipfile.ZIP_DEFLATED) as z:
    z.write(os.path.join(root, "ssp", "SystemStructure.ssd"), "SystemStructure.ssd")
    res = os.path.join(root, "ssp", "resources")
    for f in sorted(os.listdir(res)):
        z.write(os.path.join(res, f), "resources/" + f)
    for fmu in ("abs", "vehicle", "occupant"):
        z.write(os.path.join(dist, fmu + ".fmu"), "resources/%s.fmu" % fmu)
os.replace(out + ".tmp", out)
PYEOF
    echo "packaged dist/${edition:+$edition/}crash.ssp"
}

# package_system ID: dist/ID.fmu, an FMU of systems.txt (dist/crash.fmu: the whole system as one
# FMU, crate fmu-crash). Not in the generic loop of fmus.txt: it holds the other FMUs (so it is
# packaged after them), and its library links the study's models as rlibs, so it is built in a
# cargo run of its own (in one run with the models' `export` features their fmi2* symbols would
# enter it too). resources/ holds the study's SSD with each component's source renamed to
# <component>.fmu, its parameter sets, and each component's FMU.
package_system() {
    local id=$1
    log "dist/$id.fmu: the whole system as one FMU (fmu-$id, GLIBC 2.17)"
    # Its library links crashsim and so fmi-sys, which runs bindgen for the
    # target: bindgen's libclang is given the host's C headers (the declarations are the same
    # for the GLIBC 2.17 target); without them it may not find stddef.h under cargo-zigbuild.
    local resource
    resource=$(clang -print-resource-dir)
    env "BINDGEN_EXTRA_CLANG_ARGS_$ZIG_TRIPLE=-I$resource/include -I/usr/include/x86_64-linux-gnu -I/usr/include" \
        CARGO_TARGET_DIR="$ROOT/target/fmu" cargo zigbuild --release --locked --target "$ZIG_TARGET" \
        -p "fmu-$id" --features "fmu-$id/export" --lib --example "$id-artefacts"
    local stage="target/fmu-stage/$id"
    stage_fmu "$id"
    mkdir -p "$stage/resources"
    "$PY" - "$ROOT" "$stage/resources" <<'PYEOF'
import os, re, shutil, sys
root, res = sys.argv[1], sys.argv[2]
ssd = open(os.path.join(root, "ssp", "SystemStructure.ssd"), encoding="utf-8").read()
def component(m):
    name, source = m.group(2), m.group(4)
    # The component's FMU as packaged in dist/ (the SSD names resources/<id>.fmu).
    shutil.copyfile(os.path.join(root, "dist", os.path.basename(source)),
                    os.path.join(res, name + ".fmu"))
    return m.group(1) + m.group(3) + name + ".fmu" + m.group(5)
ssd, n = re.subn(r'(<ssd:Component name="([^"]+)"[^>]*?)(source=")([^"]+)(")', component, ssd)
assert n >= 1, "no component in ssp/SystemStructure.ssd"
# Parameter sets beside the SSD: resources/<x>.ssv becomes <x>.ssv.
ssd = re.sub(r'(<ssd:ParameterBinding [^>]*source=")resources/([^"]+")', r"\1\2", ssd)
open(os.path.join(res, "SystemStructure.ssd"), "w", encoding="utf-8").write(ssd)
for f in sorted(os.listdir(os.path.join(root, "ssp", "resources"))):
    shutil.copyfile(os.path.join(root, "ssp", "resources", f), os.path.join(res, f))
PYEOF
    zip_folder "$stage" "$ROOT/dist/$id.fmu"
    echo "packaged dist/$id.fmu"
    # Its FMI 3.0 edition: the same library and resources (the FMI 2.0 FMUs it runs inside).
    stage_fmi3 "$id"
    cp -r "$stage/resources" "target/fmu-stage/fmi3/$id/resources"
    zip_folder "target/fmu-stage/fmi3/$id" "$ROOT/dist/fmi3/$id.fmu"
    echo "packaged dist/fmi3/$id.fmu"
}

# package_fixture PKG ID EXAMPLE: builds the fixture crate PKG (lib ID) with its `export`
# feature in target/fmu (GLIBC 2.17, like the FMUs), writes its modelDescription.xml with its EXAMPLE binary
# (fmi2cs::xml::model_description), packages dist/fixtures/ID.fmu like package() does, validates.
package_fixture() {
    local pkg=$1 id=$2 example=$3
    local stage="target/fmu-stage/fixtures/$id"
    CARGO_TARGET_DIR="$ROOT/target/fmu" cargo zigbuild --release --locked --target "$ZIG_TARGET" \
        -p "$pkg" --features "$pkg/export"
    rm -rf "$stage"
    mkdir -p "$stage/binaries/linux64" "$stage/documentation" dist/fixtures
    CARGO_TARGET_DIR="$ROOT/target/fmu" cargo-zigbuild run --release --locked -q --target "$ZIG_TARGET" \
        -p "$pkg" --features "$pkg/export" --example "$example" -- "$stage/modelDescription.xml"
    cp "target/fmu/$ZIG_TRIPLE/release/lib$id.so" "$stage/binaries/linux64/$id.so"
    stage_win64 "$stage" "$id"
    cat LICENSE LICENSE-MIT > "$stage/documentation/LICENSE.txt"
    zip_folder "$stage" "$ROOT/dist/fixtures/$id.fmu"
    echo "packaged dist/fixtures/$id.fmu"
    "$VENV/bin/fmpy" validate "dist/fixtures/$id.fmu"
}

package_fixtures() {
    # Test fixtures (not part of the product): a second, differently written controller FMU
    # (tests/test_swap_controller.py), and a variant of it without suspension_force_rear that the
    # master must refuse, and one whose fmi2DoStep dereferences NULL in case 3 (crashsim/tests/
    # isolation.rs). Built one crate at a time so that none links another's exports.
    log "test fixtures: dist/fixtures/pi_controller.fmu, pi_controller_broken.fmu, pi_controller_segv.fmu"
    local f pkg id example
    for f in "${FIXTURES[@]}"; do
        IFS=: read -r pkg id example <<<"$f"
        package_fixture "$pkg" "$id" "$example"
    done
}

validate() {
    log "fmpy validate"
    for id in "${FMUS[@]}"; do
        "$VENV/bin/fmpy" validate "dist/$id.fmu"
    done
    [[ $MODE == run ]] && return
    for id in "${SYSTEMS[@]}"; do
        "$VENV/bin/fmpy" validate "dist/$id.fmu"
    done
    for id in "${FMUS[@]}" "${SYSTEMS[@]}"; do
        "$VENV/bin/fmpy" validate "dist/fmi3/$id.fmu"
    done
    log "SSP schema validation (fmpy.ssp.ssd.read_ssd)"
    "$PY" -c "from fmpy.ssp.ssd import read_ssd; s = read_ssd('dist/crash.ssp'); print('dist/crash.ssp:', len(s.system.elements), 'components,', len(s.system.connections), 'connections')"
}

# Headless Chromium for the test that renders each FMU's documentation/index.html (Debian package
# chromium: about 2 minutes to install on a fresh machine; only for `./build.sh test`).
install_test_prerequisites() {
    if ! command -v chromium >/dev/null; then
        log "installing Debian package chromium (headless rendering test of documentation/index.html)"
        local sudo=""
        [[ $(id -u) -ne 0 ]] && sudo="sudo"
        $sudo apt-get update -qq
        DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq chromium >/dev/null
    fi
}

references() {
    # FMI cross-check references beside each FMU: dist/<id>_ref.csv, <id>_ref.opt, <id>_in.csv
    # (python/crashsim_fmpy/crosscheck.py: inputs from one co-simulation of dist/crash.ssp, each
    # FMU then alone in FMPy).
    log "cross-check references (dist/<id>_ref.csv, _ref.opt, _in.csv)"
    local fmus=()
    for id in "${FMUS[@]}"; do fmus+=("dist/$id.fmu"); done
    rm -f dist/*_ref.csv dist/*_ref.opt dist/*_in.csv
    PYTHONPATH="$ROOT/python" "$PY" -m crashsim_fmpy.crosscheck make --ssp dist/crash.ssp --out dist "${fmus[@]}"
}

wheel() {
    # dist/crashsim_fmpy-<version>-py3-none-manylinux_2_17_x86_64.whl (python/pyproject.toml):
    # the fmpy master with the FMUs, the SSP, the scenarios and the references inside, and the
    # Rust crashsim (linked for GLIBC 2.17 by maturin with zig) as a command.
    log "the Python package: dist/crashsim_fmpy-*.whl (maturin; crashsim for GLIBC 2.17)"
    local data=python/crashsim_fmpy/data
    rm -rf "$data"
    mkdir -p "$data"
    for id in "${FMUS[@]}"; do
        cp "dist/$id.fmu" "dist/${id}_ref.csv" "dist/${id}_ref.opt" "$data/"
        if [[ -f dist/${id}_in.csv ]]; then cp "dist/${id}_in.csv" "$data/"; fi
    done
    cp dist/crash.ssp "$data/"
    target/release/crashsim scenarios > "$data/scenarios.json"
    rm -f dist/crashsim_fmpy-*.whl
    (cd python && maturin build --release --locked --zig --compatibility manylinux2014 --out "$ROOT/dist")
}

run_tests() {
    install_test_prerequisites
    log "cargo fmt --check"
    cargo fmt --all -- --check
    log "cargo clippy"
    cargo clippy --release --locked --workspace --all-targets -- -D warnings
    fmu_cargo clippy --all-targets -- -D warnings
    for id in "${SYSTEMS[@]}"; do
        CARGO_TARGET_DIR="$ROOT/target/fmu" cargo clippy --release --locked -p "fmu-$id" \
            --features "fmu-$id/export" --all-targets -- -D warnings
    done
    log "cargo test"
    cargo test --release --locked --workspace
    log "fmpy tests (pytest)"
    "$PY" -m pytest -q tests
}

install_system_packages
start_master_build
start_windows_setup
install_python_packages
build
package
package_ssp
if [[ $MODE != run ]]; then
    package_fmi3
    package_ssp fmi3
    for id in "${SYSTEMS[@]}"; do package_system "$id"; done
    package_fixtures
fi
validate
if [[ $MODE != run ]]; then
    references
    wheel
fi
case "$MODE" in
    build) ;;
    test) run_tests ;;
    run)
        log "the paper's study: crashsim study --ssp dist/crash.ssp --out results"
        target/release/crashsim study --ssp dist/crash.ssp --out results
        log "figures (results/figures)"
        "$PY" tools/plot_study.py results
        ;;
esac
