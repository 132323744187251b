//! Hostile-caller and conformance tests of the packaged FMUs.
//!
//! This crate is a tiny FMI 2.0 (and FMI 3.0, [below](#fmi-30)) Co-Simulation *importer*: it
//! `dlopen`s each packaged shared
//! library (`target/fmu/x86_64-unknown-linux-gnu/release/lib<id>.so`, the file that `./build.sh` copies into
//! `dist/<id>.fmu` as `binaries/linux64/<id>.so`) with `libloading`, resolves all 34 `fmi2*`
//! functions by name, reads the GUID, the DefaultExperiment and the variables from
//! `fmu-<id>/modelDescription.xml`, and drives instances through raw C calls, so that the tests can
//! pass anything a hostile master could: NULL pointers, freed pointers, foreign FMU states, NaN.
//!
//! Every function returns the raw `int` status (not a Rust enum), so that a status outside
//! `fmi2OK..=fmi2Fatal` would be seen instead of being undefined behaviour.
//!
//! ## FMI 3.0
//!
//! The same library exports the 75 `fmi3*` functions of `fmi3Functions.h`: [`fmu3`] loads them
//! all ([`Fns3`], declared by hand from `fmi3FunctionTypes.h`) with the FMI 3.0 description
//! `fmu-<id>/fmi3/modelDescription.xml` (the one `dist/fmi3/<id>.fmu` holds; read by the same
//! master's reader: `instantiationToken` as the GUID, `time` as the independent variable), and
//! [`Inst3`] drives an instance made by `fmi3InstantiateCoSimulation` (`resourcePath` a native
//! path with a trailing separator; `fmi3Boolean` a one-byte C `bool`). FMI 3.0's `logMessage` has
//! no instance name and no varargs: [`capture_log_message`] keeps each record under the name of
//! the instance whose sink the `instanceEnvironment` is, with `##` turned back into `#`.
//!
//! What does not depend on the edition is written once: the [`Importer`] trait (values, FMU
//! states, the life cycle) with the outputs as bit patterns, the test signal, snapshots and
//! fingerprints on top, and the [`Edition`] trait of the loaded FMUs ([`Fmu`], [`Fmu3`]), over
//! which [`Witness`], [`reach`], [`make_error`] and [`expect_refused`] are generic. The FMI 3.0
//! tests are `tests/fmi3_*.rs`, on every FMU of the lists, `crash.fmu` too.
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

mod abi;
mod abi3;
mod api;
mod calls3;
mod fmu_state;
mod fuzz;
mod guard;
mod inst;
mod inst3;
mod load;
mod log;
mod matrix;
mod md;
mod reach;
mod witness;

pub use abi::*;
pub use abi3::*;
pub use api::*;
pub use calls3::*;
pub use fmu_state::*;
pub use fuzz::*;
pub use guard::*;
pub use inst::*;
pub use inst3::*;
pub use load::*;
pub use log::*;
pub use matrix::*;
pub use md::*;
pub use reach::*;
pub use witness::*;

// `FMU_IDS` (the FMUs of `fmus.txt` and `systems.txt`) and the `per_fmu!` test macro, written by build.rs.
include!(concat!(env!("OUT_DIR"), "/fmus.rs"));
