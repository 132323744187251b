//! Each variable declared once: the [`Variables`] trait that `#[derive(fmi2cs::Variables)]`
//! implements on a model's parameter, input and output structs, and on the struct that lays the
//! groups out in value-reference order.
//!
//! ```
//! use fmi2cs::Variables;
//!
//! /// Parameters of a tiny model.
//! #[derive(Debug, PartialEq, fmi2cs::Variables)]
//! #[fmi(parameter, default)]
//! pub struct Params {
//!     /// Gain k (example default).
//!     #[fmi(start = 2.0, min = 0.0, max = 10.0)]
//!     pub gain: f64,
//!     /// Stage {i} of a curve.
//!     #[fmi(start = [1.0, 2.0], unit = "m", min = 0.0)]
//!     pub stage: [f64; 2],
//! }
//!
//! /// Outputs.
//! #[derive(fmi2cs::Variables)]
//! #[fmi(output)]
//! pub struct Outputs {
//!     /// y = k u.
//!     #[fmi(unit = "m")]
//!     pub y: f64,
//! }
//!
//! /// The model's variables in value-reference order.
//! #[derive(fmi2cs::Variables)]
//! #[fmi(group)]
//! pub struct Vars {
//!     outputs: Outputs,
//!     params: Params,
//! }
//!
//! let t = Vars::table();
//! assert_eq!(t.len(), 4);
//! assert_eq!((t[0].name, t[1].name, t[3].name), ("y", "gain", "stage_2"));
//! assert_eq!(t[3].description, "Stage 2 of a curve.");
//! assert_eq!((t[1].start, t[3].start), (Some(2.0), Some(2.0)));
//! assert_eq!(Vars::PARAMS, 1);
//! let mut io = fmi2cs::Io::from_table(t);
//! assert_eq!(Params::read(&io, Vars::PARAMS), Params::default());
//! io.set_real(1u32, 11.0);
//! let e = Params::read(&io, Vars::PARAMS).check_ranges().unwrap_err();
//! assert_eq!(e, "gain = 11 is outside its allowed range [0, 10]");
//! ```
//!
//! Attributes. On the struct, one of `parameter`, `input`, `output` (the causality of every
//! field) or `group` (every field a nested group), and `default` to derive `Default` from the
//! fields' `start` values (then every scalar field has a `start`; a nested group takes
//! `default = <expr>` or its own `Default`). On a field: `start`, `min`, `max` (inclusive, the
//! range the FMI layer enforces), `unit` (SI, as in the modelDescription), `name` (when the FMI
//! name is not the field name), `causality`, `variability`, and `flatten` with an optional
//! `prefix` for a nested group (its variables are named `<prefix><name>`; its `///` doc heads the
//! nested descriptions). The first paragraph of a field's `///` doc is the variable's description (later
//! paragraphs document the Rust field only); in an array
//! field's doc, `{i}` stands for the element's number (1-based). Field types: `f64` (Real),
//! `i32` and `usize` (Integer), `bool` (Boolean), arrays of these, and nested groups.

use crate::{Causality, Initial, Io, VarType, Variability, Variable};

pub use fmi2cs_derive::Variables;

/// A group of FMI variables stored as the fields of a struct (implemented by
/// `#[derive(fmi2cs::Variables)]`; see the [module documentation](self)).
pub trait Variables: Sized {
    /// Number of scalar variables in the group.
    const COUNT: usize;

    /// Appends the group's variables to `out`, in value-reference order, with the fields of
    /// `start` as start values (none for outputs), every name prefixed with `prefix`, and
    /// `context` (the enclosing group's doc) heading the descriptions of a nested group.
    fn declare(start: Option<&Self>, prefix: &str, context: &str, out: &mut Vec<Variable>);

    /// Reads the group from `io`, its first variable at value reference `base`.
    fn read(io: &Io, base: usize) -> Self;

    /// Writes the group into `io`, its first variable at value reference `base`.
    fn write(&self, io: &mut Io, base: usize);

    /// The group's own table (value references from 0), built once.
    fn table() -> &'static [Variable];

    /// The start values, for groups that derive `Default` (`#[fmi(default)]`).
    fn defaults() -> Option<Self> {
        None
    }

    /// Checks every value against its declared range (and Reals for being finite), with the
    /// message the FMI layer gives: variable name, value and allowed range.
    fn check_ranges(&self) -> Result<(), String> {
        let table = Self::table();
        let mut io = Io::from_table(table);
        self.write(&mut io, 0);
        for (vr, var) in table.iter().enumerate() {
            let value = io.raw(vr);
            if !value.is_finite() {
                return Err(format!(
                    "{} = {} is not a finite number; allowed range {}",
                    var.name,
                    value,
                    var.range_text()
                ));
            }
            var.check_range(value)?;
        }
        Ok(())
    }
}

/// One scalar variable as the derive declares it (not for direct use).
#[doc(hidden)]
pub struct ScalarDecl<'a> {
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Option<Variability>,
    /// The field's name (or its `name` attribute); with `prefix` and `index` the FMI name is
    /// `<prefix><name>` or `<prefix><name>_<index>`.
    pub name: &'static str,
    pub index: Option<usize>,
    pub prefix: &'a str,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: &'static str,
    /// The doc's first paragraph; `{i}` in it stands for `index`.
    pub description: &'static str,
    pub context: &'a str,
}

/// Static storage for the names and descriptions the derive composes at run time (prefixed or
/// numbered ones), so that no table points into the heap: an FMU library that a master unloads
/// with `dlclose` leaves no memory behind (the GUID is kept the same way, see
/// [`crate::xml::guid_of`]). Each table is built once per process, so the space is bounded.
struct Arena {
    bytes: std::cell::UnsafeCell<[u8; ARENA_BYTES]>,
    used: std::sync::Mutex<usize>,
}

const ARENA_BYTES: usize = 1 << 16;

// SAFETY: bytes are written only under the `used` lock, each range once, before the `&str` over
// it is handed out; handed-out ranges are never written again.
unsafe impl Sync for Arena {}

static ARENA: Arena = Arena {
    bytes: std::cell::UnsafeCell::new([0; ARENA_BYTES]),
    used: std::sync::Mutex::new(0),
};

/// `s` as a `&'static str` in the arena (on the heap, leaked, if the arena is full).
fn intern(s: String) -> &'static str {
    let mut used = ARENA.used.lock().unwrap_or_else(|e| e.into_inner());
    let (start, n) = (*used, s.len());
    if ARENA_BYTES - start < n {
        return Box::leak(s.into_boxed_str());
    }
    *used += n;
    // SAFETY: [start, start + n) lies inside the arena, was never handed out, and is written
    // here once under the lock; it holds a copy of valid UTF-8.
    unsafe {
        let at = (ARENA.bytes.get() as *mut u8).add(start);
        std::ptr::copy_nonoverlapping(s.as_ptr(), at, n);
        std::str::from_utf8_unchecked(std::slice::from_raw_parts(at, n))
    }
}

/// Appends one derived scalar with the attributes the FMI 2.0 standard expects for its
/// causality: parameters fixed and exact, inputs continuous (Reals) or discrete, outputs
/// calculated (no start), continuous Reals unless declared discrete.
#[doc(hidden)]
pub fn declare_scalar(out: &mut Vec<Variable>, d: ScalarDecl) {
    let continuous = if d.ty == VarType::Real {
        Variability::Continuous
    } else {
        Variability::Discrete
    };
    let (variability, initial, start) = match d.causality {
        Causality::Parameter => (Variability::Fixed, Some(Initial::Exact), d.start),
        Causality::Input => (continuous, None, d.start),
        Causality::Output => (continuous, Some(Initial::Calculated), None),
        _ => (continuous, Some(Initial::Exact), d.start),
    };
    let name = match (d.prefix, d.index) {
        ("", None) => d.name,
        (p, None) => intern(format!("{p}{}", d.name)),
        (p, Some(i)) => intern(format!("{p}{}_{i}", d.name)),
    };
    let doc = match d.index {
        Some(i) if d.description.contains("{i}") => {
            std::borrow::Cow::Owned(d.description.replace("{i}", &i.to_string()))
        }
        _ => std::borrow::Cow::Borrowed(d.description),
    };
    let description = match (d.context, doc) {
        ("", std::borrow::Cow::Borrowed(s)) => s,
        ("", std::borrow::Cow::Owned(s)) => intern(s),
        (c, s) => intern(format!("{c}: {s}")),
    };
    out.push(Variable {
        name,
        ty: d.ty,
        causality: d.causality,
        variability: d.variability.unwrap_or(variability),
        initial,
        start,
        min: d.min,
        max: d.max,
        unit: (!d.unit.is_empty()).then_some(d.unit),
        description,
    });
}

/// The value reference of the variable `name` in `table`, if it has one.
pub fn value_reference(table: &[Variable], name: &str) -> Option<crate::ValueRef> {
    table
        .iter()
        .position(|v| v.name == name)
        .map(|i| i as crate::ValueRef)
}

/// The checks every model's own tests run (one call each): its table is well formed for a
/// modelDescription of either edition, every start value lies in its declared range, and the model initializes
/// from its start values (so the defaults also pass the checks between parameters).
pub fn self_check<M: crate::Model>() -> Result<(), String> {
    let table = M::variables();
    crate::fmi3::xml::check_table(table)?;
    for v in table {
        if let Some(start) = v.start {
            v.check_range(start)
                .map_err(|e| format!("start value: {e}"))?;
        }
    }
    M::initialize(&Io::from_table(table), 0.0).map(|_| ())
}
