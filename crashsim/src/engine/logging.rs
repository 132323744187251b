//! FMU log messages: the `fmi` crate's logger callback forwards them to the `log` facade; this
//! logger prints warnings and errors to stderr and remembers the last error of each thread, so
//! that a failed call can say why.

use std::cell::RefCell;
use std::sync::Once;

thread_local! {
    static LAST_ERROR: RefCell<Option<String>> = const { RefCell::new(None) };
}

struct FmuLogger;

static LOGGER: FmuLogger = FmuLogger;

impl log::Log for FmuLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::Level::Warn
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let msg = format!("{}: {}", record.target(), record.args());
        if record.level() == log::Level::Error {
            LAST_ERROR.with(|e| *e.borrow_mut() = Some(msg.clone()));
        }
        if std::env::var_os("CRASHSIM_QUIET").is_none() {
            // Not eprintln!: it panics on a closed stderr, and this runs inside the FMU's
            // logger callback, where no panic may go.
            use std::io::Write;
            let _ = writeln!(std::io::stderr(), "[{}] {msg}", record.level());
        }
    }

    fn flush(&self) {}
}

/// Installs the logger (once per process).
pub fn init() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if log::set_logger(&LOGGER).is_ok() {
            log::set_max_level(log::LevelFilter::Warn);
        }
    });
}

/// Forgets the last error (before a call whose failure should be explained).
pub fn clear_last_error() {
    init();
    LAST_ERROR.with(|e| *e.borrow_mut() = None);
}

/// `": <last error>"` if an FMU logged an error on this thread, else empty.
pub fn last_error_suffix() -> String {
    LAST_ERROR.with(|e| {
        e.borrow_mut()
            .take()
            .map(|m| format!(" ({m})"))
            .unwrap_or_default()
    })
}
