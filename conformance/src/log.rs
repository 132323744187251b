//! Logging: the capturing logger and what it keeps.

use crate::status_name;
use std::ffi::{c_char, c_void, CStr};
use std::sync::Mutex;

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
    pub(crate) records: Mutex<Vec<Record>>,
    /// The instance name, for FMI 3.0, whose `logMessage` is not given one (the records of an
    /// FMI 3.0 instance carry it, so that they read as the FMI 2.0 ones).
    pub(crate) owner: Vec<u8>,
}

impl LogSink {
    /// The sink of the FMI 3.0 instance named `owner`.
    pub fn owned_by(owner: &[u8]) -> LogSink {
        LogSink {
            records: Mutex::default(),
            owner: owner.to_vec(),
        }
    }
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

impl LogSink {
    /// Keeps a record of the C strings `category` and `message` (with the escape `escaped`
    /// turned back into `plain`). Never panics.
    unsafe fn push(
        &self,
        instance: Vec<u8>,
        status: i32,
        category: *const c_char,
        message: *const c_char,
        escaped: &str,
        plain: &str,
    ) {
        let rec = Record {
            instance,
            status,
            category: String::from_utf8_lossy(&cstr_bytes(category)).into_owned(),
            message: String::from_utf8_lossy(&cstr_bytes(message)).replace(escaped, plain),
        };
        if let Ok(mut r) = self.records.lock() {
            r.push(rec);
        }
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
    sink.push(cstr_bytes(instance), status, category, message, "%%", "%");
}

/// The `logMessage` callback given to every FMI 3.0 instance (`instanceEnvironment` is its
/// [`LogSink`]). FMI 3.0 escapes `#` as `##` (a single `#` delimits a value reference); the
/// message is kept with `##` turned back into `#`. Never panics.
pub unsafe extern "C" fn capture_log_message(
    env: *mut c_void,
    status: i32,
    category: *const c_char,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    let sink = &*(env as *const LogSink);
    sink.push(sink.owner.clone(), status, category, message, "##", "#");
}
