//! The verdict on one cell of a state matrix (one call in one state), for both editions.

use crate::*;

/// What the standard's table (and the FMU's documented capabilities) say of a call in a state.
#[derive(Clone, Debug)]
pub enum Expect<'a> {
    /// The instance is Fatal: the call returns Fatal and logs, in logStatusFatal, a record
    /// containing the fragment.
    Fatal(String),
    /// The call is allowed: it returns `status`; with `reason`, a record containing it is logged,
    /// else only OK records; afterwards the instance is in state `next`.
    Allowed {
        status: i32,
        reason: Option<&'a str>,
        next: &'a str,
    },
    /// The call is refused: Error, a record in logStatusError naming the instance and containing
    /// the fragment, and the instance as it was (`before`, its fingerprint).
    Refused(String),
}

/// Checks the outcome `st` of a call on `inst` (whose log held only this call's records) against
/// `expect`; `ctxt` describes the cell for a failure. Returns the message logged for a refusal
/// (or the documented reason), for the report.
#[track_caller]
pub fn judge<I: Importer>(
    inst: &I,
    st: i32,
    expect: Expect,
    before: &Option<Vec<u8>>,
    ctxt: &dyn Fn() -> String,
) -> String {
    let log = inst.sink().records();
    match expect {
        Expect::Fatal(want) => {
            assert_eq!(st, FATAL, "{}", ctxt());
            assert!(
                log.iter().any(|r| r.status == FATAL
                    && r.category == "logStatusFatal"
                    && r.message.contains(&want)),
                "{}",
                ctxt()
            );
            want
        }
        Expect::Allowed {
            status,
            reason,
            next,
        } => {
            assert_eq!(st, status, "{} (expected {})", ctxt(), status_name(status));
            let reported = match reason {
                None => {
                    assert!(
                        log.iter().all(|r| r.status == OK),
                        "an accepted call logged a problem: {}",
                        ctxt()
                    );
                    String::new()
                }
                Some(m) => {
                    assert!(log.iter().any(|r| r.message.contains(m)), "{}", ctxt());
                    m.to_string()
                }
            };
            let after = inst
                .machine_state()
                .expect("the state after an accepted call");
            assert_eq!(after, next, "{}", ctxt());
            reported
        }
        Expect::Refused(want) => {
            assert_eq!(st, ERROR, "{} (not allowed: expected an error)", ctxt());
            let r = log
                .iter()
                .find(|r| r.message.contains(&want))
                .unwrap_or_else(|| panic!("no '{want}' logged; {}", ctxt()));
            assert_eq!((r.status, r.category.as_str()), (ERROR, "logStatusError"));
            assert_eq!(r.instance, inst.name());
            assert_eq!(
                &inst.fingerprint(),
                before,
                "the refused call changed the instance; {}",
                ctxt()
            );
            r.message.clone()
        }
    }
}

/// The valid arguments of the FMU-state calls of a cell: a live FMU state and a valid
/// serialization of this FMU.
pub struct Ctx {
    pub state: FmuState,
    pub bytes: Vec<u8>,
}

/// A cell ready for its call: a fresh instance named `name` in `state`, a helper instance in
/// StepComplete, the FMU-state arguments (from the instance, or the helper where the instance
/// cannot give them: Fatal, or a state holding NaN), the fingerprint before the call; the log
/// is cleared.
pub struct Cell<F: Edition> {
    pub helper: F::Inst,
    pub inst: F::Inst,
    pub ctx: Ctx,
    pub before: Option<Vec<u8>>,
}

impl<F: Edition> Cell<F> {
    pub fn new(fmu: &'static F, name: &str, state: Reach) -> Cell<F> {
        let helper = reach(fmu, "helper", Reach::StepComplete);
        let inst = reach(fmu, name, state);
        let (st, s) = if state == Reach::Fatal {
            helper.get_state()
        } else {
            inst.get_state()
        };
        assert_eq!(st, OK);
        let bytes = inst
            .snapshot()
            .unwrap_or_else(|| helper.snapshot().unwrap());
        let before = inst.fingerprint();
        inst.sink().clear();
        Cell {
            helper,
            inst,
            ctx: Ctx { state: s, bytes },
            before,
        }
    }

    /// Frees what is left of the FMU state (unless the call freed it); FMU states belong to the
    /// FMU, not to one instance, so the helper can free them all.
    pub fn finish(mut self) {
        if !self.ctx.state.is_null() {
            let st = self.helper.free_state(&mut self.ctx.state);
            assert_eq!(st, OK, "{}", self.helper.sink().text());
        }
    }
}
