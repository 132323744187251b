//! Loading: each FMU's shared library and model description, once per process.

use crate::{Fns, Fns3, ModelDescription, FMU_IDS};
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

/// One loaded FMU (its shared library stays loaded for the life of the process).
pub struct Fmu {
    pub id: &'static str,
    pub so: PathBuf,
    pub md: ModelDescription,
    pub f: Fns,
    _lib: libloading::Library,
}

// SAFETY: the function pointers are plain code addresses; the library is never unloaded.
unsafe impl Sync for Fmu {}
unsafe impl Send for Fmu {}

pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .unwrap()
        .to_path_buf()
}

/// The shared library of FMU `id`: `target/fmu/x86_64-unknown-linux-gnu/release/lib<id>.so`
/// (build.sh links it for GLIBC 2.17 with cargo-zigbuild), or else the one inside `dist/<id>.fmu`
/// (extracted with `unzip`).
pub fn library_path(id: &str) -> PathBuf {
    let root = workspace_root();
    let so = root.join(format!(
        "target/fmu/x86_64-unknown-linux-gnu/release/lib{id}.so"
    ));
    if so.is_file() {
        return so;
    }
    let fmu = root.join(format!("dist/{id}.fmu"));
    if fmu.is_file() {
        let dir = std::env::temp_dir().join(format!("conformance-{}-{id}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let ok = std::process::Command::new("unzip")
            .args(["-o", "-q"])
            .arg(&fmu)
            .arg(format!("binaries/linux64/{id}.so"))
            .arg("-d")
            .arg(&dir)
            .status()
            .map(|s| s.success())
            .unwrap_or(false);
        let out = dir.join(format!("binaries/linux64/{id}.so"));
        if ok && out.is_file() {
            return out;
        }
    }
    panic!(
        "{} (and dist/{id}.fmu) missing: run ./build.sh first (in {})",
        so.display(),
        root.display()
    );
}

/// The model description `fmu-<id>/<xml>` (read by the master's reader), the shared library
/// and its path.
fn open(id: &'static str, xml: &str) -> (ModelDescription, PathBuf, libloading::Library) {
    let root = workspace_root();
    let xml_path = root.join(format!("fmu-{id}/{xml}"));
    let text = std::fs::read_to_string(&xml_path)
        .unwrap_or_else(|e| panic!("{}: {e}: run ./build.sh first", xml_path.display()));
    let md =
        ModelDescription::parse(&text).unwrap_or_else(|e| panic!("{}: {e}", xml_path.display()));
    assert_eq!(md.model_identifier, id);
    let so = library_path(id);
    // SAFETY: loading our own FMU; its initializers are Rust std only.
    let lib = unsafe { libloading::Library::new(&so) }
        .unwrap_or_else(|e| panic!("dlopen {}: {e}: run ./build.sh first", so.display()));
    (md, so, lib)
}

fn load(id: &'static str) -> Fmu {
    let (md, so, lib) = open(id, "modelDescription.xml");
    macro_rules! sym {
        ($name:literal) => {
            // SAFETY: the symbol is declared with the FMI 2.0 signature above.
            *unsafe { lib.get(concat!($name, "\0").as_bytes()) }
                .unwrap_or_else(|e| panic!("{}: {} not exported: {e}", so.display(), $name))
        };
    }
    let f = Fns {
        get_types_platform: sym!("fmi2GetTypesPlatform"),
        get_version: sym!("fmi2GetVersion"),
        set_debug_logging: sym!("fmi2SetDebugLogging"),
        instantiate: sym!("fmi2Instantiate"),
        free_instance: sym!("fmi2FreeInstance"),
        setup_experiment: sym!("fmi2SetupExperiment"),
        enter_initialization_mode: sym!("fmi2EnterInitializationMode"),
        exit_initialization_mode: sym!("fmi2ExitInitializationMode"),
        terminate: sym!("fmi2Terminate"),
        reset: sym!("fmi2Reset"),
        get_real: sym!("fmi2GetReal"),
        get_integer: sym!("fmi2GetInteger"),
        get_boolean: sym!("fmi2GetBoolean"),
        get_string: sym!("fmi2GetString"),
        set_real: sym!("fmi2SetReal"),
        set_integer: sym!("fmi2SetInteger"),
        set_boolean: sym!("fmi2SetBoolean"),
        set_string: sym!("fmi2SetString"),
        get_fmu_state: sym!("fmi2GetFMUstate"),
        set_fmu_state: sym!("fmi2SetFMUstate"),
        free_fmu_state: sym!("fmi2FreeFMUstate"),
        serialized_fmu_state_size: sym!("fmi2SerializedFMUstateSize"),
        serialize_fmu_state: sym!("fmi2SerializeFMUstate"),
        deserialize_fmu_state: sym!("fmi2DeSerializeFMUstate"),
        get_directional_derivative: sym!("fmi2GetDirectionalDerivative"),
        set_real_input_derivatives: sym!("fmi2SetRealInputDerivatives"),
        get_real_output_derivatives: sym!("fmi2GetRealOutputDerivatives"),
        do_step: sym!("fmi2DoStep"),
        cancel_step: sym!("fmi2CancelStep"),
        get_status: sym!("fmi2GetStatus"),
        get_real_status: sym!("fmi2GetRealStatus"),
        get_integer_status: sym!("fmi2GetIntegerStatus"),
        get_boolean_status: sym!("fmi2GetBooleanStatus"),
        get_string_status: sym!("fmi2GetStringStatus"),
    };
    Fmu {
        id,
        so,
        md,
        f,
        _lib: lib,
    }
}

/// The loaded FMU `id` (one of [`FMU_IDS`]); loaded once per process.
pub fn fmu(id: &str) -> &'static Fmu {
    static CELLS: [OnceLock<Fmu>; FMU_IDS.len()] = [const { OnceLock::new() }; FMU_IDS.len()];
    let i = FMU_IDS
        .iter()
        .position(|x| *x == id)
        .unwrap_or_else(|| panic!("unknown FMU {id}"));
    CELLS[i].get_or_init(|| load(FMU_IDS[i]))
}

/// One loaded FMU, FMI 3.0 edition: the same shared library as [`Fmu`] (it exports both sets of
/// functions), the FMI 3.0 model description `fmu-<id>/fmi3/modelDescription.xml` (what
/// `dist/fmi3/<id>.fmu` holds), the 75 `fmi3*` functions.
pub struct Fmu3 {
    pub id: &'static str,
    pub so: PathBuf,
    pub md: ModelDescription,
    pub f: Fns3,
    _lib: libloading::Library,
}

// SAFETY: as for `Fmu`.
unsafe impl Sync for Fmu3 {}
unsafe impl Send for Fmu3 {}

/// The loaded FMU `id` in its FMI 3.0 edition; loaded once per process.
pub fn fmu3(id: &str) -> &'static Fmu3 {
    static CELLS: [OnceLock<Fmu3>; FMU_IDS.len()] = [const { OnceLock::new() }; FMU_IDS.len()];
    let i = FMU_IDS
        .iter()
        .position(|x| *x == id)
        .unwrap_or_else(|| panic!("unknown FMU {id}"));
    CELLS[i].get_or_init(|| {
        let id = FMU_IDS[i];
        let (md, so, lib) = open(id, "fmi3/modelDescription.xml");
        assert_eq!(
            md.fmi_version,
            crate::FmiVersion::V3,
            "fmu-{id}/fmi3/modelDescription.xml"
        );
        let f = Fns3::load(&lib, &so);
        Fmu3 {
            id,
            so,
            md,
            f,
            _lib: lib,
        }
    })
}
