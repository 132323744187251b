//! FMU states of an instance, and reading and forging serialized states.

use crate::{FmuState, Importer, Inst, LogSink, ERROR, OK};
use std::ffi::c_char;

impl Inst {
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

    /// The state-machine state recorded in the serialized FMU state (`"snapshot":{"state":..}`).
    /// Where the FMU state cannot be serialized (it holds NaN), the state is read from the
    /// refusal of fmi2CancelStep, which is never allowed in a synchronous FMU and names the
    /// state ("illegal call sequence: fmi2CancelStep in state X"); that record is dropped again.
    pub fn machine_state(&self) -> Option<String> {
        if let Some(s) = self.snapshot().and_then(|b| snapshot_state(&b)) {
            return Some(s);
        }
        probe_state(
            &self.log,
            || unsafe { (self.f().cancel_step)(self.c) },
            "illegal call sequence: fmi2CancelStep in state ",
            None,
        )
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        self.free();
    }
}

/// The state an instance is in, read from the refusal of a call that is refused in every state
/// and names it: `call` must return fmi2Error/fmi3Error and log `key` followed by the state name
/// (up to `end`, or the end of the message). The probe's record is dropped again.
pub fn probe_state(
    log: &LogSink,
    call: impl FnOnce() -> i32,
    key: &str,
    end: Option<&str>,
) -> Option<String> {
    let saved = log.take();
    let st = call();
    let probe = log.take();
    log.records
        .lock()
        .unwrap_or_else(|e| e.into_inner())
        .extend(saved);
    if st != ERROR {
        return None;
    }
    probe.iter().find_map(|r| {
        let i = r.message.find(key)? + key.len();
        let rest = &r.message[i..];
        let j = end.map_or(Some(rest.len()), |e| rest.find(e))?;
        Some(rest[..j].to_string())
    })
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
