//! Hostile-caller and conformance tests of the packaged FMUs.
//!
//! This crate is a tiny FMI 2.0 Co-Simulation *importer*: it `dlopen`s each packaged shared
//! library (`target/fmu/x86_64-unknown-linux-gnu/release/lib<id>.so`, the file that `./build.sh` copies into
//! `dist/<id>.fmu` as `binaries/linux64/<id>.so`) with `libloading`, resolves all 34 `fmi2*`
//! functions by name, reads the GUID, the DefaultExperiment and the variables from
//! `fmu-<id>/modelDescription.xml`, and drives instances through raw C calls, so that the tests can
//! pass anything a hostile master could: NULL pointers, freed pointers, foreign FMU states, NaN.
//!
//! Every function returns the raw `int` status (not a Rust enum), so that a status outside
//! `fmi2OK..=fmi2Fatal` would be seen instead of being undefined behaviour.
//!
//! ## The logger
//!
//! `fmi2CallbackLogger` is C-variadic, which stable Rust cannot define. The FMUs of this project
//! always pass a pre-formatted message (with `%` doubled) and no variadic arguments, so the
//! logger here is an ordinary 5-argument `extern "C"` function, stored in a `#[repr(C)]`
//! callback struct whose `logger` field is declared non-variadic. On x86_64 System V (the only
//! platform the FMUs are built for) calling a non-variadic function through a variadic pointer
//! is sound when no variadic arguments are passed: the caller only additionally sets `%al`, which
//! the callee ignores. The message has `%%` turned back into `%`.
//!
//! ## Pointer reuse
//!
//! The FMUs refuse freed instance pointers through a registry of live addresses. If the
//! allocator hands a freed address to a *new* instance of the same FMU, the old pointer is
//! valid again (the ABA problem of any pointer registry). Tests that call through a freed pointer
//! therefore do it inside [`exclusive`], which keeps every other thread of the test process from
//! instantiating meanwhile (all instantiation goes through [`Inst::try_new`], which takes the
//! shared side of the same lock).

#![allow(clippy::missing_safety_doc)]
// FMU states and instances are opaque handles passed to the FMU, which checks each against its
// registry before use; passing dangling or foreign handles is exactly what these tests do.
#![allow(clippy::not_unsafe_ptr_arg_deref)]

use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, OnceLock, RwLock};

pub type Component = *mut c_void;
pub type FmuState = *mut c_void;
pub type Vr = u32;

pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;
pub const FATAL: i32 = 4;

pub const CO_SIMULATION: i32 = 1;
pub const MODEL_EXCHANGE: i32 = 0;

/// `fmi2StatusKind`.
pub const DO_STEP_STATUS: i32 = 0;
pub const PENDING_STATUS: i32 = 1;
pub const LAST_SUCCESSFUL_TIME: i32 = 2;
pub const TERMINATED: i32 = 3;

pub fn status_name(s: i32) -> &'static str {
    match s {
        OK => "fmi2OK",
        WARNING => "fmi2Warning",
        DISCARD => "fmi2Discard",
        ERROR => "fmi2Error",
        FATAL => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "(not an fmi2Status)",
    }
}

// `FMU_IDS` (the FMUs of `fmus.txt` and `systems.txt`) and the `per_fmu!` test macro, written by build.rs.
include!(concat!(env!("OUT_DIR"), "/fmus.rs"));

// ---- the C ABI as seen by an importer --------------------------------------------------------

pub type Logger =
    unsafe extern "C" fn(*mut c_void, *const c_char, i32, *const c_char, *const c_char);

/// `fmi2CallbackFunctions` with a non-variadic logger (see the crate docs).
#[repr(C)]
pub struct Callbacks {
    pub logger: Option<Logger>,
    pub allocate_memory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub free_memory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub step_finished: Option<unsafe extern "C" fn(*mut c_void, i32)>,
    pub component_environment: *mut c_void,
}

type FnC = unsafe extern "C" fn(Component) -> i32;
type FnGet<T> = unsafe extern "C" fn(Component, *const Vr, usize, *mut T) -> i32;
type FnSet<T> = unsafe extern "C" fn(Component, *const Vr, usize, *const T) -> i32;
type FnStatus<T> = unsafe extern "C" fn(Component, i32, *mut T) -> i32;

/// Every FMI 2.0 Co-Simulation function, resolved from the shared library.
#[allow(clippy::type_complexity)]
pub struct Fns {
    pub get_types_platform: unsafe extern "C" fn() -> *const c_char,
    pub get_version: unsafe extern "C" fn() -> *const c_char,
    pub set_debug_logging: unsafe extern "C" fn(Component, i32, usize, *const *const c_char) -> i32,
    pub instantiate: unsafe extern "C" fn(
        *const c_char,
        i32,
        *const c_char,
        *const c_char,
        *const Callbacks,
        i32,
        i32,
    ) -> Component,
    pub free_instance: unsafe extern "C" fn(Component),
    pub setup_experiment: unsafe extern "C" fn(Component, i32, f64, f64, i32, f64) -> i32,
    pub enter_initialization_mode: FnC,
    pub exit_initialization_mode: FnC,
    pub terminate: FnC,
    pub reset: FnC,
    pub get_real: FnGet<f64>,
    pub get_integer: FnGet<i32>,
    pub get_boolean: FnGet<i32>,
    pub get_string: FnGet<*const c_char>,
    pub set_real: FnSet<f64>,
    pub set_integer: FnSet<i32>,
    pub set_boolean: FnSet<i32>,
    pub set_string: FnSet<*const c_char>,
    pub get_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> i32,
    pub set_fmu_state: unsafe extern "C" fn(Component, FmuState) -> i32,
    pub free_fmu_state: unsafe extern "C" fn(Component, *mut FmuState) -> i32,
    pub serialized_fmu_state_size: unsafe extern "C" fn(Component, FmuState, *mut usize) -> i32,
    pub serialize_fmu_state: unsafe extern "C" fn(Component, FmuState, *mut c_char, usize) -> i32,
    pub deserialize_fmu_state:
        unsafe extern "C" fn(Component, *const c_char, usize, *mut FmuState) -> i32,
    pub get_directional_derivative: unsafe extern "C" fn(
        Component,
        *const Vr,
        usize,
        *const Vr,
        usize,
        *const f64,
        *mut f64,
    ) -> i32,
    pub set_real_input_derivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const i32, *const f64) -> i32,
    pub get_real_output_derivatives:
        unsafe extern "C" fn(Component, *const Vr, usize, *const i32, *mut f64) -> i32,
    pub do_step: unsafe extern "C" fn(Component, f64, f64, i32) -> i32,
    pub cancel_step: FnC,
    pub get_status: FnStatus<i32>,
    pub get_real_status: FnStatus<f64>,
    pub get_integer_status: FnStatus<i32>,
    pub get_boolean_status: FnStatus<i32>,
    pub get_string_status: FnStatus<*const c_char>,
}

/// The 34 function names (what FMPy's FMU2Slave binds), in the order of the standard.
pub const FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

// ---- the model description -----------------------------------------------------------------

/// The base types of the variables: fmi2cs's own (an fmi2cs FMU has no String variables).
pub use fmi2cs::VarType;

#[derive(Clone, Debug)]
pub struct Var {
    pub name: String,
    pub vr: Vr,
    pub ty: VarType,
    pub causality: String,
    pub variability: String,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Var {
    pub fn is_input(&self) -> bool {
        self.causality == "input"
    }
    pub fn is_output(&self) -> bool {
        self.causality == "output"
    }
    pub fn is_parameter(&self) -> bool {
        self.causality == "parameter"
    }
}

#[derive(Clone, Debug)]
pub struct ModelDescription {
    pub guid: String,
    pub model_identifier: String,
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
    pub can_interpolate_inputs: bool,
    pub vars: Vec<Var>,
}

type XmlNode<'a, 'i> = roxmltree::Node<'a, 'i>;

/// The attribute `name` of element `n` (entities already resolved by the XML parser).
fn attr<'a>(n: XmlNode<'a, '_>, name: &str) -> Result<&'a str, String> {
    n.attribute(name)
        .ok_or_else(|| format!("<{}> has no attribute {name}", n.tag_name().name()))
}

/// An `xs:boolean` attribute value.
fn xs_bool(n: XmlNode, name: &str, value: &str) -> Result<bool, String> {
    match value {
        "true" | "1" => Ok(true),
        "false" | "0" => Ok(false),
        v => Err(format!(
            "<{} {name}=\"{v}\">: not a boolean (allowed: true, false, 1, 0)",
            n.tag_name().name()
        )),
    }
}

/// An optional numeric attribute; present but not a number is an error.
fn number(n: XmlNode, name: &str) -> Result<Option<f64>, String> {
    n.attribute(name)
        .map(|v| {
            v.trim()
                .parse()
                .map_err(|_| format!("<{} {name}=\"{v}\">: not a number", n.tag_name().name()))
        })
        .transpose()
}

/// The one child element `name` of `parent`.
fn child<'a, 'i>(parent: XmlNode<'a, 'i>, name: &str) -> Result<XmlNode<'a, 'i>, String> {
    let mut found = parent.children().filter(|n| n.has_tag_name(name));
    match (found.next(), found.next()) {
        (Some(n), None) => Ok(n),
        (None, _) => Err(format!(
            "<{}> has no <{name}> element",
            parent.tag_name().name()
        )),
        (Some(_), Some(_)) => Err(format!(
            "<{}> has more than one <{name}> element",
            parent.tag_name().name()
        )),
    }
}

impl Var {
    /// One `<ScalarVariable>` element with its type element (`<Real>`, `<Integer>`, `<Boolean>`).
    fn parse(sv: XmlNode) -> Result<Var, String> {
        let name = attr(sv, "name")?;
        let ctx = |e: String| format!("ScalarVariable \"{name}\": {e}");
        let vr_text = attr(sv, "valueReference").map_err(ctx)?;
        let vr = vr_text.trim().parse().map_err(|_| {
            ctx(format!(
                "valueReference = \"{vr_text}\" is not an unsigned 32-bit integer (0..={})",
                u32::MAX
            ))
        })?;
        let types = [VarType::Real, VarType::Integer, VarType::Boolean];
        let te = sv
            .children()
            .find(|n| n.is_element())
            .ok_or_else(|| ctx("no type element (one of <Real>, <Integer>, <Boolean>)".into()))?;
        let tag = te.tag_name().name();
        let ty = types
            .into_iter()
            .find(|t| t.as_str() == tag)
            .ok_or_else(|| {
                ctx(format!(
                    "type <{tag}> is not supported (allowed: <Real>, <Integer>, <Boolean>)"
                ))
            })?;
        let start = match (ty, te.attribute("start")) {
            (VarType::Boolean, Some(s)) => Some(xs_bool(te, "start", s).map_err(ctx)? as u8 as f64),
            _ => number(te, "start").map_err(ctx)?,
        };
        Ok(Var {
            name: name.to_string(),
            vr,
            ty,
            causality: sv.attribute("causality").unwrap_or("local").to_string(),
            variability: sv
                .attribute("variability")
                .unwrap_or("continuous")
                .to_string(),
            start,
            min: number(te, "min").map_err(ctx)?,
            max: number(te, "max").map_err(ctx)?,
        })
    }
}

impl ModelDescription {
    /// Reads the few facts the tests need from a modelDescription.xml, parsed as XML (any
    /// layout, attribute order, quoting and entities). `Err` names what is missing or malformed.
    pub fn parse(xml: &str) -> Result<ModelDescription, String> {
        let doc =
            roxmltree::Document::parse(xml).map_err(|e| format!("not well-formed XML: {e}"))?;
        let root = doc.root_element();
        if !root.has_tag_name("fmiModelDescription") {
            return Err(format!(
                "the root element is <{}>, not <fmiModelDescription>",
                root.tag_name().name()
            ));
        }
        let cs = child(root, "CoSimulation")?;
        let de = child(root, "DefaultExperiment")?;
        let vars = child(root, "ModelVariables")?
            .children()
            .filter(|n| n.has_tag_name("ScalarVariable"))
            .map(Var::parse)
            .collect::<Result<Vec<_>, _>>()?;
        let required = |n: XmlNode, name: &str| {
            number(n, name)?.ok_or_else(|| format!("<DefaultExperiment> has no attribute {name}"))
        };
        Ok(ModelDescription {
            guid: attr(root, "guid")?.to_string(),
            model_identifier: attr(cs, "modelIdentifier")?.to_string(),
            start_time: number(de, "startTime")?.unwrap_or(0.0),
            stop_time: required(de, "stopTime")?,
            step_size: required(de, "stepSize")?,
            can_interpolate_inputs: match cs.attribute("canInterpolateInputs") {
                Some(v) => xs_bool(cs, "canInterpolateInputs", v)?,
                None => false,
            },
            vars,
        })
    }

    pub fn inputs(&self, ty: VarType) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(move |v| v.is_input() && v.ty == ty)
    }

    pub fn outputs(&self) -> impl Iterator<Item = &Var> {
        self.vars.iter().filter(|v| v.is_output())
    }

    pub fn first(&self, pred: impl Fn(&Var) -> bool) -> Option<&Var> {
        self.vars.iter().find(|v| pred(v))
    }

    /// One past the highest value reference.
    pub fn vr_end(&self) -> Vr {
        self.vars.iter().map(|v| v.vr + 1).max().unwrap_or(0)
    }
}

// ---- loading ---------------------------------------------------------------------------------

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

fn load(id: &'static str) -> Fmu {
    let root = workspace_root();
    let xml_path = root.join(format!("fmu-{id}/modelDescription.xml"));
    let xml = std::fs::read_to_string(&xml_path)
        .unwrap_or_else(|e| panic!("{}: {e}: run ./build.sh first", xml_path.display()));
    let md =
        ModelDescription::parse(&xml).unwrap_or_else(|e| panic!("{}: {e}", xml_path.display()));
    assert_eq!(md.model_identifier, id);
    let so = library_path(id);
    // SAFETY: loading our own FMU; its initializers are Rust std only.
    let lib = unsafe { libloading::Library::new(&so) }
        .unwrap_or_else(|e| panic!("dlopen {}: {e}: run ./build.sh first", so.display()));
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

// ---- logging ---------------------------------------------------------------------------------

#[derive(Clone, Debug, PartialEq)]
pub struct Record {
    /// The instance name exactly as the FMU passed it (raw bytes).
    pub instance: Vec<u8>,
    pub status: i32,
    pub category: String,
    pub message: String,
}

impl std::fmt::Display for Record {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "[{}] {} {}: {}",
            String::from_utf8_lossy(&self.instance),
            status_name(self.status),
            self.category,
            self.message
        )
    }
}

/// Where one instance's log messages go (its address is the `componentEnvironment`).
#[derive(Default, Debug)]
pub struct LogSink {
    records: Mutex<Vec<Record>>,
}

impl LogSink {
    pub fn records(&self) -> Vec<Record> {
        self.records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clone()
    }
    pub fn clear(&self) {
        self.records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .clear();
    }
    pub fn take(&self) -> Vec<Record> {
        std::mem::take(&mut *self.records.lock().unwrap_or_else(|e| e.into_inner()))
    }
    pub fn text(&self) -> String {
        let r = self.records();
        if r.is_empty() {
            return "(nothing logged)".into();
        }
        r.iter()
            .map(|r| r.to_string())
            .collect::<Vec<_>>()
            .join("\n")
    }
    /// The first record whose message contains every fragment.
    pub fn find(&self, fragments: &[&str]) -> Option<Record> {
        self.records()
            .into_iter()
            .find(|r| fragments.iter().all(|f| r.message.contains(f)))
    }
}

unsafe fn cstr_bytes(p: *const c_char) -> Vec<u8> {
    if p.is_null() {
        b"(NULL)".to_vec()
    } else {
        CStr::from_ptr(p).to_bytes().to_vec()
    }
}

/// The logger given to every instance. Never panics (a panic here would abort: it is `extern "C"`).
pub unsafe extern "C" fn capture_logger(
    env: *mut c_void,
    instance: *const c_char,
    status: i32,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let sink = &*(env as *const LogSink);
    let rec = Record {
        instance: cstr_bytes(instance),
        status,
        category: String::from_utf8_lossy(&cstr_bytes(category)).into_owned(),
        message: String::from_utf8_lossy(&cstr_bytes(message)).replace("%%", "%"),
    };
    if let Ok(mut r) = sink.records.lock() {
        r.push(rec);
    }
}

// ---- instances -------------------------------------------------------------------------------

static INSTANTIATE: RwLock<()> = RwLock::new(());

/// Runs `f` while no other thread of this process instantiates (see the crate docs).
pub fn exclusive<R>(f: impl FnOnce() -> R) -> R {
    let _g = INSTANTIATE.write().unwrap_or_else(|e| e.into_inner());
    f()
}

/// The `fmuResourceLocation` an instance of FMU `id` gets: the `resources/` folder build.sh staged
/// for it (`target/fmu-stage/<id>/resources/`, where a system FMU such as crash.fmu finds the
/// FMUs it holds), else `dist/` (the FMUs of `fmus.txt` read nothing from it).
pub fn resource_location(id: &str) -> String {
    let staged = workspace_root().join(format!("target/fmu-stage/{id}/resources"));
    let dir = if staged.is_dir() {
        staged
    } else {
        workspace_root().join("dist")
    };
    format!("file://{}/", dir.display())
}

/// How to call `fmi2Instantiate`.
#[derive(Clone, Debug)]
pub struct InstantiateArgs {
    pub name: Option<Vec<u8>>,
    pub fmu_type: i32,
    pub guid: Option<String>,
    pub resource_location: Option<String>,
    pub with_callbacks: bool,
    pub with_logger: bool,
    pub logging_on: bool,
    /// Sets `FMI2CS_TEST_PANIC` to `FUNCTION@NAME` (this function, for this instance's name only)
    /// for the duration of the call: instances that a system FMU creates meanwhile, in another
    /// test's thread, carry other names and do not take the hook.
    pub panic_in: Option<String>,
}

impl InstantiateArgs {
    pub fn new(fmu: &Fmu, name: &str) -> Self {
        InstantiateArgs {
            name: Some(name.as_bytes().to_vec()),
            fmu_type: CO_SIMULATION,
            guid: Some(fmu.md.guid.clone()),
            resource_location: Some(resource_location(fmu.id)),
            with_callbacks: true,
            with_logger: true,
            logging_on: false,
            panic_in: None,
        }
    }
}

/// One FMU instance with a capturing logger. Dropping it frees the instance.
pub struct Inst {
    pub fmu: &'static Fmu,
    pub c: Component,
    pub log: Arc<LogSink>,
    pub name: Vec<u8>,
    /// The FMU's time as this importer tracks it (start time, plus every accepted step).
    pub t: f64,
    freed: bool,
    _cb: Box<Callbacks>,
}

// SAFETY: the standard allows an instance to be used from any one thread at a time.
unsafe impl Send for Inst {}

impl Inst {
    /// `fmi2Instantiate` with the given arguments; `Err` carries what was logged.
    pub fn try_new(fmu: &'static Fmu, a: &InstantiateArgs) -> Result<Inst, Vec<Record>> {
        let log = Arc::new(LogSink::default());
        let cb = Box::new(Callbacks {
            logger: if a.with_logger {
                Some(capture_logger)
            } else {
                None
            },
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: Arc::as_ptr(&log) as *mut c_void,
        });
        let name = a
            .name
            .clone()
            .map(|n| CString::new(n).expect("name without NUL"));
        let guid = a.guid.clone().map(|g| CString::new(g).unwrap());
        let res = a
            .resource_location
            .clone()
            .map(|r| CString::new(r).unwrap());
        let p = |s: &Option<CString>| s.as_ref().map_or(std::ptr::null(), |s| s.as_ptr());
        let call = || unsafe {
            (fmu.f.instantiate)(
                p(&name),
                a.fmu_type,
                p(&guid),
                p(&res),
                if a.with_callbacks {
                    &*cb as *const Callbacks
                } else {
                    std::ptr::null()
                },
                0,
                a.logging_on as i32,
            )
        };
        let c = match &a.panic_in {
            None => {
                let _g = INSTANTIATE.read().unwrap_or_else(|e| e.into_inner());
                call()
            }
            Some(func) => exclusive(|| {
                let name = String::from_utf8_lossy(a.name.as_deref().unwrap_or_default());
                std::env::set_var("FMI2CS_TEST_PANIC", format!("{func}@{name}"));
                let c = call();
                std::env::remove_var("FMI2CS_TEST_PANIC");
                c
            }),
        };
        if c.is_null() {
            return Err(log.records());
        }
        Ok(Inst {
            fmu,
            c,
            log,
            name: a.name.clone().unwrap_or_default(),
            t: fmu.md.start_time,
            freed: false,
            _cb: cb,
        })
    }

    /// A new instance (panics if `fmi2Instantiate` returns NULL).
    pub fn new(fmu: &'static Fmu, name: &str) -> Inst {
        Inst::try_new(fmu, &InstantiateArgs::new(fmu, name))
            .unwrap_or_else(|log| panic!("{}: fmi2Instantiate returned NULL: {log:?}", fmu.id))
    }

    /// A new instance whose model panics on purpose in `function` (`FMI2CS_TEST_PANIC`).
    pub fn with_panic(fmu: &'static Fmu, name: &str, function: &str) -> Inst {
        let mut a = InstantiateArgs::new(fmu, name);
        a.panic_in = Some(function.to_string());
        Inst::try_new(fmu, &a).expect("fmi2Instantiate returned NULL")
    }

    pub fn f(&self) -> &'static Fns {
        &self.fmu.f
    }

    pub fn md(&self) -> &'static ModelDescription {
        &self.fmu.md
    }

    /// `fmi2FreeInstance` (once; a second call of this method does nothing).
    pub fn free(&mut self) {
        if !self.freed {
            unsafe { (self.fmu.f.free_instance)(self.c) };
            self.freed = true;
        }
    }

    /// Marks the instance as freed without calling the FMU (after a test freed it by hand).
    pub fn forget(&mut self) {
        self.freed = true;
    }

    // -- life cycle --

    pub fn setup(&mut self, stop: Option<f64>) -> i32 {
        let start = self.md().start_time;
        let st = unsafe {
            (self.f().setup_experiment)(
                self.c,
                0,
                0.0,
                start,
                stop.is_some() as i32,
                stop.unwrap_or(0.0),
            )
        };
        if st == OK {
            self.t = start;
        }
        st
    }
    pub fn enter_init(&mut self) -> i32 {
        unsafe { (self.f().enter_initialization_mode)(self.c) }
    }
    pub fn exit_init(&mut self) -> i32 {
        unsafe { (self.f().exit_initialization_mode)(self.c) }
    }
    pub fn terminate(&mut self) -> i32 {
        unsafe { (self.f().terminate)(self.c) }
    }
    pub fn reset(&mut self) -> i32 {
        let st = unsafe { (self.f().reset)(self.c) };
        if st == OK {
            self.t = self.md().start_time;
        }
        st
    }
    /// setupExperiment (without stop time), enter and exit initialization; all must be OK.
    pub fn init(&mut self) -> &mut Self {
        for (what, st) in [
            ("fmi2SetupExperiment", self.setup(None)),
            ("fmi2EnterInitializationMode", self.enter_init()),
            ("fmi2ExitInitializationMode", self.exit_init()),
        ] {
            assert_eq!(st, OK, "{}: {what}: {}", self.fmu.id, self.log.text());
        }
        self
    }
    pub fn do_step(&mut self, t: f64, h: f64) -> i32 {
        let st = unsafe { (self.f().do_step)(self.c, t, h, 1) };
        if st == OK {
            self.t = t + h;
        }
        st
    }
    /// A step from the tracked time; must be OK.
    pub fn step_ok(&mut self, h: f64) {
        let t = self.t;
        let st = self.do_step(t, h);
        assert_eq!(
            st,
            OK,
            "{}: fmi2DoStep({t}, {h}): {}",
            self.fmu.id,
            self.log.text()
        );
    }

    // -- values --

    pub fn get_real(&self, vrs: &[Vr]) -> (i32, Vec<f64>) {
        let mut v = vec![0.0; vrs.len()];
        let st = unsafe { (self.f().get_real)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (st, v)
    }
    pub fn get_integer(&self, vrs: &[Vr]) -> (i32, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let st = unsafe { (self.f().get_integer)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (st, v)
    }
    pub fn get_boolean(&self, vrs: &[Vr]) -> (i32, Vec<i32>) {
        let mut v = vec![0; vrs.len()];
        let st = unsafe { (self.f().get_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        (st, v)
    }
    pub fn set_real(&mut self, vrs: &[Vr], vals: &[f64]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_real)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    pub fn set_integer(&mut self, vrs: &[Vr], vals: &[i32]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_integer)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    pub fn set_boolean(&mut self, vrs: &[Vr], vals: &[i32]) -> i32 {
        assert_eq!(vrs.len(), vals.len());
        unsafe { (self.f().set_boolean)(self.c, vrs.as_ptr(), vrs.len(), vals.as_ptr()) }
    }
    /// Sets a variable by name from an f64 (converted to the variable's type).
    pub fn set_by_name(&mut self, name: &str, value: f64) -> i32 {
        let v = self
            .md()
            .vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"));
        match v.ty {
            VarType::Real => self.set_real(&[v.vr], &[value]),
            VarType::Integer => self.set_integer(&[v.vr], &[value as i32]),
            VarType::Boolean => self.set_boolean(&[v.vr], &[(value != 0.0) as i32]),
        }
    }

    /// Reads one variable with the Get function of its type: the status and the value as an
    /// IEEE-754 bit pattern (Integers and Booleans widened as unsigned 32-bit numbers).
    pub fn read_bits(&self, v: &Var) -> (i32, u64) {
        match v.ty {
            VarType::Real => {
                let (st, x) = self.get_real(&[v.vr]);
                (st, x[0].to_bits())
            }
            VarType::Integer => {
                let (st, x) = self.get_integer(&[v.vr]);
                (st, x[0] as u32 as u64)
            }
            VarType::Boolean => {
                let (st, x) = self.get_boolean(&[v.vr]);
                (st, x[0] as u32 as u64)
            }
        }
    }

    /// Every output, as IEEE-754 bit patterns (Integers and Booleans widened), for bit-identical
    /// comparisons. Panics unless the reads return OK.
    pub fn outputs_bits(&self) -> Vec<u64> {
        self.md()
            .outputs()
            .map(|v| {
                let (st, b) = self.read_bits(v);
                assert_eq!(st, OK, "{}: {}", v.name, self.log.text());
                b
            })
            .collect()
    }

    /// Sets every Real input to the deterministic test signal for step `k` (see [`signal`]).
    pub fn drive_inputs(&mut self, k: usize) {
        let md = self.md();
        let (vrs, vals): (Vec<Vr>, Vec<f64>) = md
            .inputs(VarType::Real)
            .enumerate()
            .map(|(i, v)| (v.vr, signal(md, v, i, k)))
            .unzip();
        let st = self.set_real(&vrs, &vals);
        assert_eq!(
            st,
            OK,
            "{}: setting inputs: {}",
            self.fmu.id,
            self.log.text()
        );
    }

    // -- FMU state --

    pub fn get_state(&self) -> (i32, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = unsafe { (self.f().get_fmu_state)(self.c, &mut s) };
        (st, s)
    }
    pub fn set_state(&mut self, s: FmuState) -> i32 {
        unsafe { (self.f().set_fmu_state)(self.c, s) }
    }
    pub fn free_state(&self, s: &mut FmuState) -> i32 {
        unsafe { (self.f().free_fmu_state)(self.c, s) }
    }
    pub fn serialize(&self, s: FmuState) -> (i32, Vec<u8>) {
        let mut n = 0usize;
        let st = unsafe { (self.f().serialized_fmu_state_size)(self.c, s, &mut n) };
        if st != OK {
            return (st, Vec::new());
        }
        let mut buf = vec![0u8; n];
        let st = unsafe {
            (self.f().serialize_fmu_state)(self.c, s, buf.as_mut_ptr() as *mut c_char, n)
        };
        (st, buf)
    }
    pub fn deserialize(&self, bytes: &[u8]) -> (i32, FmuState) {
        let mut s: FmuState = std::ptr::null_mut();
        let st = unsafe {
            (self.f().deserialize_fmu_state)(
                self.c,
                bytes.as_ptr() as *const c_char,
                bytes.len(),
                &mut s,
            )
        };
        (st, s)
    }

    /// The instance's complete observable state as a serialized FMU state (get, serialize,
    /// free); `None` if any of the three calls is refused (for example in Fatal).
    pub fn snapshot(&self) -> Option<Vec<u8>> {
        let (st, mut s) = self.get_state();
        if st != OK {
            return None;
        }
        let (st2, bytes) = self.serialize(s);
        let st3 = self.free_state(&mut s);
        (st2 == OK && st3 == OK).then_some(bytes)
    }

    /// Everything observable about the instance, to check that a refused call changed nothing:
    /// the serialized FMU state, or (where it cannot be serialized) the state name and every
    /// variable's value read back.
    pub fn fingerprint(&self) -> Option<Vec<u8>> {
        if let Some(b) = self.snapshot() {
            return Some(b);
        }
        let (st, s) = self.get_state();
        if st != OK {
            return None;
        }
        let mut s = s;
        self.free_state(&mut s);
        let mut out = Vec::new();
        for v in &self.md().vars {
            out.extend_from_slice(&self.read_bits(v).1.to_le_bytes());
        }
        Some(out)
    }

    /// The state-machine state recorded in the serialized FMU state (`"snapshot":{"state":..}`).
    /// Where the FMU state cannot be serialized (it holds NaN), the state is read from the
    /// refusal of fmi2CancelStep, which is never allowed in a synchronous FMU and names the
    /// state ("illegal call sequence: fmi2CancelStep in state X"); that record is dropped again.
    pub fn machine_state(&self) -> Option<String> {
        if let Some(s) = self.snapshot().and_then(|b| snapshot_state(&b)) {
            return Some(s);
        }
        let saved = self.log.take();
        let st = unsafe { (self.f().cancel_step)(self.c) };
        let probe = self.log.take();
        self.log
            .records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .extend(saved);
        if st != ERROR {
            return None;
        }
        let key = "illegal call sequence: fmi2CancelStep in state ";
        probe.iter().find_map(|r| {
            r.message
                .find(key)
                .map(|i| r.message[i + key.len()..].to_string())
        })
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        self.free();
    }
}

/// The state name inside a serialized FMU state of fmi2cs.
pub fn snapshot_state(bytes: &[u8]) -> Option<String> {
    let text = std::str::from_utf8(bytes).ok()?;
    let key = "\"snapshot\":{\"state\":\"";
    let i = text.find(key)? + key.len();
    let j = text[i..].find('"')? + i;
    Some(text[i..j].to_string())
}

/// Rewrites the state-machine state inside a serialized FMU state and fixes its checksum (the
/// FNV-1a 128 of the snapshot's JSON text). Used to reach the Error state for an FMU whose model
/// cannot fail (abs): the result is exactly the buffer the FMU would have written in Error.
pub fn forge_state(bytes: &[u8], new_state: &str) -> Vec<u8> {
    let text = std::str::from_utf8(bytes).expect("UTF-8 FMU state");
    let key = "\"snapshot\":";
    let i = text.find(key).expect("no snapshot") + key.len();
    let snap = &text[i..text.len() - 1];
    let old = snapshot_state(bytes).unwrap();
    let snap = snap.replacen(
        &format!("{{\"state\":\"{old}\""),
        &format!("{{\"state\":\"{new_state}\""),
        1,
    );
    let ck = fmi2cs::xml::fnv128(&snap);
    let head = &text[..i];
    let ck_key = "\"checksum\":\"";
    let a = head.find(ck_key).unwrap() + ck_key.len();
    let b = head[a..].find('"').unwrap() + a;
    format!("{}{}{}{}}}", &head[..a], ck, &head[b..], snap).into_bytes()
}

/// The deterministic input signal of the tests: Real input number `i` at step `k`, a slow sine
/// around the start value, clamped to the declared range.
pub fn signal(_md: &ModelDescription, v: &Var, i: usize, k: usize) -> f64 {
    let base = v.start.unwrap_or(0.0);
    let x = base + 1.0 + (0.013 * k as f64 * (i + 1) as f64 + i as f64).sin();
    x.clamp(v.min.unwrap_or(f64::MIN), v.max.unwrap_or(f64::MAX))
}

/// An undisturbed instance that steps with the deterministic inputs and records every output
/// after each step (bit patterns); the reference to compare disturbed runs with.
pub struct Witness {
    pub inst: Inst,
    pub k: usize,
    pub trace: Vec<Vec<u64>>,
}

impl Witness {
    pub fn new(fmu: &'static Fmu, name: &str) -> Witness {
        let mut inst = Inst::new(fmu, name);
        inst.init();
        Witness {
            inst,
            k: 0,
            trace: Vec::new(),
        }
    }
    pub fn step(&mut self) {
        self.inst.drive_inputs(self.k);
        let h = self.inst.md().step_size;
        self.inst.step_ok(h);
        self.trace.push(self.inst.outputs_bits());
        self.k += 1;
    }
    pub fn steps(&mut self, n: usize) {
        for _ in 0..n {
            self.step();
        }
    }
    /// A fresh witness's trace of `n` steps.
    pub fn reference(fmu: &'static Fmu, n: usize) -> Vec<Vec<u64>> {
        let mut w = Witness::new(fmu, "reference");
        w.steps(n);
        w.trace
    }
    /// Asserts that nothing was logged and that the trace equals `reference` (bit for bit).
    pub fn assert_matches(&self, reference: &[Vec<u64>]) {
        let recs = self.inst.log.records();
        assert!(
            recs.is_empty(),
            "the witness logged: {}",
            self.inst.log.text()
        );
        assert!(reference.len() >= self.trace.len());
        for (k, (a, b)) in self.trace.iter().zip(reference).enumerate() {
            assert_eq!(
                a, b,
                "{}: witness differs from the undisturbed run at step {k}",
                self.inst.fmu.id
            );
        }
    }
}

/// Resident set size of this process in bytes (`/proc/self/statm`, field 2).
pub fn rss_bytes() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").expect("/proc/self/statm");
    let pages: u64 = s.split_whitespace().nth(1).unwrap().parse().unwrap();
    // SAFETY: sysconf has no preconditions.
    let page = unsafe { sysconf_pagesize() };
    pages * page
}

unsafe fn sysconf_pagesize() -> u64 {
    extern "C" {
        fn sysconf(name: i32) -> i64;
    }
    const SC_PAGESIZE: i32 = 30; // glibc x86_64
    sysconf(SC_PAGESIZE) as u64
}

/// Asserts a refused call: status `expected` and a logged record containing every fragment.
#[track_caller]
pub fn expect_refused(inst: &Inst, st: i32, expected: i32, fragments: &[&str]) -> Record {
    assert_eq!(
        st,
        expected,
        "{}: expected {} got {}; log:\n{}",
        inst.fmu.id,
        status_name(expected),
        status_name(st),
        inst.log.text()
    );
    let rec = inst.log.find(fragments).unwrap_or_else(|| {
        panic!(
            "{}: no log record containing {fragments:?}; log:\n{}",
            inst.fmu.id,
            inst.log.text()
        )
    });
    assert_eq!(rec.status, expected, "{rec}");
    assert_eq!(rec.instance, inst.name, "{rec}");
    rec
}

// ---- reaching the states of the state machine -------------------------------------------------

/// The states of FMI 2.0 Co-Simulation (section 4.2.4) that a synchronous FMU can be brought to
/// from outside. (StepInProgress, StepFailed and StepCanceled need an asynchronous fmi2DoStep
/// that returns fmi2Pending or fmi2Discard, which these FMUs never do.)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Reach {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    Error,
    Fatal,
}

impl Reach {
    pub const ALL: [Reach; 6] = [
        Reach::Instantiated,
        Reach::InitializationMode,
        Reach::StepComplete,
        Reach::Terminated,
        Reach::Error,
        Reach::Fatal,
    ];
    /// The name the FMUs use in their messages (and in a serialized FMU state).
    pub fn name(self) -> &'static str {
        match self {
            Reach::Instantiated => "Instantiated",
            Reach::InitializationMode => "InitializationMode",
            Reach::StepComplete => "StepComplete",
            Reach::Terminated => "Terminated",
            Reach::Error => "Error",
            Reach::Fatal => "Fatal",
        }
    }
}

/// Drives a fresh instance into the Error state with a genuine model failure where the model can
/// fail (vehicle: every input 1e308 overflows the state to NaN; occupant: inputs of 1e10 make
/// the accelerations non-finite). The abs controller cannot fail in fmi2DoStep, so for it the
/// Error state is restored from an FMU state recorded in Error (see [`forge_state`]).
pub fn make_error(inst: &mut Inst) {
    let md = inst.md();
    let vrs: Vec<Vr> = md.inputs(VarType::Real).map(|v| v.vr).collect();
    match inst.fmu.id {
        "vehicle" | "occupant" => {
            let big = if inst.fmu.id == "vehicle" {
                1e308
            } else {
                1e10
            };
            assert_eq!(inst.set_real(&vrs, &vec![big; vrs.len()]), OK);
            let t = inst.t;
            let st = inst.do_step(t, md.step_size);
            assert_eq!(st, ERROR, "{}: the failing step returned {st}", inst.fmu.id);
            assert!(
                inst.log.find(&["fmi2DoStep from t =", "failed"]).is_some(),
                "{}",
                inst.log.text()
            );
        }
        _ => {
            let bytes = inst.snapshot().expect("snapshot");
            let forged = forge_state(&bytes, "Error");
            let (st, mut s) = inst.deserialize(&forged);
            assert_eq!(st, OK, "forged Error state refused: {}", inst.log.text());
            assert_eq!(inst.set_state(s), OK, "{}", inst.log.text());
            assert_eq!(inst.free_state(&mut s), OK);
        }
    }
    assert_eq!(inst.machine_state().as_deref(), Some("Error"));
    inst.log.clear();
}

/// A fresh instance brought to `state` (StepComplete, Terminated: after one step from the start
/// time, so the FMU's time is one step size). For Fatal the model panics in fmi2DoStep through the
/// `FMI2CS_TEST_PANIC` hook. The log is cleared.
pub fn reach(fmu: &'static Fmu, name: &str, state: Reach) -> Inst {
    let mut inst = if state == Reach::Fatal {
        Inst::with_panic(fmu, name, "fmi2DoStep")
    } else {
        Inst::new(fmu, name)
    };
    let h = fmu.md.step_size;
    match state {
        Reach::Instantiated => {}
        Reach::InitializationMode => {
            assert_eq!(inst.setup(None), OK);
            assert_eq!(inst.enter_init(), OK);
        }
        Reach::StepComplete | Reach::Terminated | Reach::Error => {
            inst.init();
            inst.step_ok(h);
            if state == Reach::Terminated {
                assert_eq!(inst.terminate(), OK);
            }
            if state == Reach::Error {
                make_error(&mut inst);
            }
        }
        Reach::Fatal => {
            inst.init();
            let st = inst.do_step(inst.t, h);
            assert_eq!(st, FATAL, "{}", inst.log.text());
            assert!(inst
                .log
                .find(&[
                    "fmi2DoStep: internal error (panic: test hook: panic on purpose in fmi2DoStep)"
                ])
                .is_some());
        }
    }
    if state != Reach::Fatal {
        assert_eq!(inst.machine_state().as_deref(), Some(state.name()));
    }
    inst.log.clear();
    inst
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The same facts as fmi2cs writes them (one element per line), in another layout: one
    /// line, other attribute order, single quotes, entities, comments, a second type element's
    /// worth of white space, and the DefaultExperiment before the variables.
    const ONE_LINE: &str = "<?xml version='1.0' encoding='UTF-8'?><!-- c --><fmiModelDescription \
        fmiVersion='2.0' modelName='m &amp; n' guid='{a&quot;b}'><CoSimulation \
        canInterpolateInputs='1' modelIdentifier='m'/><DefaultExperiment stepSize='1e-3' \
        stopTime=' 2 '/><ModelVariables><!-- v --><ScalarVariable valueReference='3' \
        name='x&lt;1&gt;' causality='input'>\n\n  <Real max='5' start='0.5' min='-5'/>\
        </ScalarVariable><ScalarVariable name='on' valueReference='0' variability='fixed' \
        causality='parameter'><Boolean start='true'/></ScalarVariable><ScalarVariable \
        name='k' valueReference='1'><Integer/></ScalarVariable></ModelVariables>\
        </fmiModelDescription>";

    #[test]
    fn any_layout_parses_to_the_same_facts() {
        let md = ModelDescription::parse(ONE_LINE).unwrap();
        assert_eq!(md.guid, "{a\"b}");
        assert_eq!(md.model_identifier, "m");
        assert_eq!(
            (md.start_time, md.stop_time, md.step_size),
            (0.0, 2.0, 1e-3)
        );
        assert!(md.can_interpolate_inputs);
        let x = &md.vars[0];
        assert_eq!((x.name.as_str(), x.vr, x.ty), ("x<1>", 3, VarType::Real));
        assert_eq!((x.start, x.min, x.max), (Some(0.5), Some(-5.0), Some(5.0)));
        assert!(x.is_input() && x.variability == "continuous");
        let on = &md.vars[1];
        assert_eq!((on.ty, on.start), (VarType::Boolean, Some(1.0)));
        assert!(on.is_parameter() && on.variability == "fixed");
        let k = &md.vars[2];
        assert_eq!(
            (k.ty, k.start, k.causality.as_str()),
            (VarType::Integer, None, "local")
        );
        assert_eq!(md.vr_end(), 4);
    }

    #[test]
    fn every_model_description_of_the_project_parses_as_written_and_on_one_line() {
        for id in FMU_IDS {
            let path = workspace_root().join(format!("fmu-{id}/modelDescription.xml"));
            let Ok(xml) = std::fs::read_to_string(&path) else {
                panic!("{}: missing: run ./build.sh first", path.display());
            };
            let md = ModelDescription::parse(&xml).unwrap();
            assert_eq!(md.model_identifier, id);
            assert!(!md.vars.is_empty(), "{id}: no variables");
            let flat = ModelDescription::parse(&xml.replace('\n', " ")).unwrap();
            assert_eq!(format!("{flat:?}"), format!("{md:?}"), "{id}");
        }
    }

    #[test]
    fn malformed_descriptions_are_refused_naming_what_is_wrong() {
        // (ONE_LINE with `from` replaced by `to`, or the whole text where `from` is empty.)
        let cases = [
            ("", "<fmiModelDescription guid='g'>", "not well-formed XML"),
            ("", "<fmu/>", "the root element is <fmu>, not <fmiModelDescription>"),
            ("guid='{a&quot;b}'", "", "<fmiModelDescription> has no attribute guid"),
            ("CoSimulation", "ModelExchange", "<fmiModelDescription> has no <CoSimulation> element"),
            ("stepSize='1e-3'", "", "<DefaultExperiment> has no attribute stepSize"),
            ("' 2 '", "'soon'", "<DefaultExperiment stopTime=\"soon\">: not a number"),
            ("canInterpolateInputs='1'", "canInterpolateInputs='yes'",
                "<CoSimulation canInterpolateInputs=\"yes\">: not a boolean (allowed: true, false, 1, 0)"),
            ("valueReference='3'", "valueReference='-3'",
                "ScalarVariable \"x<1>\": valueReference = \"-3\" is not an unsigned 32-bit integer (0..=4294967295)"),
            ("<Integer/>", "<String/>",
                "ScalarVariable \"k\": type <String> is not supported (allowed: <Real>, <Integer>, <Boolean>)"),
            ("<Integer/>", "", "ScalarVariable \"k\": no type element"),
            ("start='0.5'", "start='half'", "ScalarVariable \"x<1>\": <Real start=\"half\">: not a number"),
            ("start='true'", "start='yes'", "ScalarVariable \"on\": <Boolean start=\"yes\">: not a boolean"),
            ("<ModelVariables>", "<DefaultExperiment stopTime='1' stepSize='1'/><ModelVariables>",
                "<fmiModelDescription> has more than one <DefaultExperiment> element"),
        ];
        for (from, to, want) in cases {
            let xml = if from.is_empty() {
                to.to_string()
            } else {
                ONE_LINE.replace(from, to)
            };
            assert_ne!(xml, ONE_LINE, "{from:?} is not in the sample");
            let e = ModelDescription::parse(&xml).expect_err(want);
            assert!(e.contains(want), "{e:?} does not contain {want:?}");
        }
    }
}
