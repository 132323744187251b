//! The FMUs' log messages: the `fmi` crate's logger callback forwards them to the `log` facade,
//! and this one logger takes them. It remembers the last error of each thread, so that a failed
//! call can say why, and passes each message on: to stderr (warnings and errors; the master,
//! [`init`]) or to a function ([`init_forwarding`]: an FMU that holds a system, `crash.fmu`,
//! hands its inner FMUs' messages to its own master's logger).

use std::cell::RefCell;
use std::sync::{Once, OnceLock};

thread_local! {
    static LAST_ERROR: RefCell<Option<String>> = const { RefCell::new(None) };
}

/// Where messages go instead of stderr: the level and `target: message`.
pub type Forward = fn(log::Level, &str);

static FORWARD: OnceLock<Forward> = OnceLock::new();

struct FmuLogger;

static LOGGER: FmuLogger = FmuLogger;

impl log::Log for FmuLogger {
    fn enabled(&self, metadata: &log::Metadata) -> bool {
        metadata.level() <= log::max_level()
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let msg = format!("{}: {}", record.target(), record.args());
        if record.level() == log::Level::Error {
            LAST_ERROR.with(|e| *e.borrow_mut() = Some(msg.clone()));
        }
        if let Some(forward) = FORWARD.get() {
            forward(record.level(), &msg);
        } else if std::env::var_os("CRASHSIM_QUIET").is_none() {
            // Not eprintln!: it panics on a closed stderr, and this runs inside the FMU's
            // logger callback, where no panic may go.
            use std::io::Write;
            let _ = writeln!(std::io::stderr(), "[{}] {msg}", record.level());
        }
    }

    fn flush(&self) {}
}

fn install(level: log::LevelFilter) {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        if log::set_logger(&LOGGER).is_ok() {
            log::set_max_level(level);
        }
    });
}

/// Installs the logger (once per process): warnings and errors to stderr.
pub fn init() {
    install(log::LevelFilter::Warn);
}

/// Installs the logger with every message from info up passed to `forward` instead of stderr;
/// called before anything else of the engine (the first installation stays).
pub fn init_forwarding(forward: Forward) {
    let _ = FORWARD.set(forward);
    install(log::LevelFilter::Info);
}

/// Forgets the last error (before a call whose failure should be explained).
pub fn clear_last_error() {
    init();
    LAST_ERROR.with(|e| *e.borrow_mut() = None);
}

/// The last error an FMU logged on this thread, taken (so it is told once).
pub fn take_last_error() -> Option<String> {
    LAST_ERROR.with(|e| e.borrow_mut().take())
}

/// `" (<last error>)"` if an FMU logged an error on this thread, else empty.
pub fn last_error_suffix() -> String {
    take_last_error()
        .map(|m| format!(" ({m})"))
        .unwrap_or_default()
}
