//! SIGINT, SIGTERM and SIGHUP, caught so that a command stops its workers and removes its
//! staging folder (exit status 128 + the signal).

use crate::Error;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

/// The signals that stop a study or a sweep: the first asks for a clean stop, a second ends the program.
pub struct Signals {
    which: Arc<AtomicUsize>,
}

impl Signals {
    pub fn install() -> Result<Signals, Error> {
        use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
        let stop = Arc::new(AtomicBool::new(false));
        let which = Arc::new(AtomicUsize::new(0));
        for sig in [SIGINT, SIGTERM, SIGHUP] {
            let e = |e: std::io::Error| Error::new(format!("cannot catch signal {sig}: {e}"));
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&stop))
                .map_err(e)?;
            signal_hook::flag::register(sig, Arc::clone(&stop)).map_err(e)?;
            signal_hook::flag::register_usize(sig, Arc::clone(&which), sig as usize).map_err(e)?;
        }
        Ok(Signals { which })
    }

    pub fn caught(&self) -> Option<i32> {
        match self.which.load(Ordering::SeqCst) {
            0 => None,
            s => Some(s as i32),
        }
    }
}
