//! FMU states as bytes: `fmi2SerializeFMUstate` and `fmi2DeSerializeFMUstate`, and the checks
//! a restored state must pass.

use super::{Edition, Snapshot, State};
use crate::Model;
use serde::{Deserialize, Serialize};

/// The serialized form: a header that names the FMU and its GUID, a checksum of the snapshot,
/// then the snapshot.
#[derive(Serialize, Deserialize)]
#[serde(bound = "", deny_unknown_fields)]
struct Envelope<M: Model> {
    format: String,
    model_identifier: String,
    guid: String,
    checksum: String,
    snapshot: Snapshot<M>,
}

pub(super) const FORMAT: &str = "fmi2cs-fmu-state-2";

fn checksum<M: Model>(snap: &Snapshot<M>) -> String {
    let text = serde_json::to_string(snap).expect("an FMU state is always serializable");
    crate::xml::fnv128(&text)
}

/// What an FMU state of `edition` is tied to: the GUID (FMI 2.0) or the instantiationToken
/// (FMI 3.0), so that a state of one edition is refused by the other.
fn token<M: Model>(edition: Edition) -> &'static str {
    match edition {
        Edition::Fmi2 => crate::guid::<M>(),
        Edition::Fmi3 => crate::fmi3::instantiation_token::<M>(),
    }
}

/// Serializes an FMU state of an instance of `edition` (JSON with exact float round-trip).
pub fn serialize_state<M: Model>(snap: &Snapshot<M>, edition: Edition) -> Vec<u8> {
    let env = Envelope::<M> {
        format: FORMAT.to_string(),
        model_identifier: M::info().model_identifier.to_string(),
        guid: token::<M>(edition).to_string(),
        checksum: checksum(snap),
        snapshot: snap.clone(),
    };
    serde_json::to_vec(&env).expect("an FMU state is always serializable")
}

/// Checks that a snapshot is one this layer could have taken for an instance of `edition`: a
/// model exists exactly in the states after initialization, the state exists in the edition
/// (an FMI 3.0 instance is never in StepFailed), the value arrays fit the table, and the model
/// accepts its own restored state.
pub fn check_snapshot<M: Model>(snap: &Snapshot<M>, edition: Edition) -> Result<(), String> {
    if edition == Edition::Fmi3 && snap.state == State::StepFailed {
        return Err("the FMU state is in state StepFailed, which FMI 3.0 does not have".into());
    }
    let needs_model = matches!(
        snap.state,
        State::StepComplete | State::StepFailed | State::Terminated
    );
    if snap.state == State::Fatal {
        return Err("the FMU state was taken in state Fatal".to_string());
    }
    if needs_model && snap.model.is_none() {
        return Err(format!(
            "the FMU state is in state {} but has no model",
            snap.state.name()
        ));
    }
    if !snap.io.fits(M::variables().len()) {
        return Err("the FMU state has the wrong number of variables".to_string());
    }
    if !(snap.time.is_finite() && snap.start_time.is_finite()) {
        return Err("the FMU state has a time that is not finite".to_string());
    }
    if let Some(m) = &snap.model {
        m.check_restored()?;
    }
    Ok(())
}

/// Reads a serialized FMU state for an instance of `edition`; refuses a truncated, foreign or
/// corrupt buffer, or one of the other edition, with a reason.
pub fn deserialize_state<M: Model>(bytes: &[u8], edition: Edition) -> Result<Snapshot<M>, String> {
    let env: Envelope<M> = serde_json::from_slice(bytes)
        .map_err(|e| format!("not a serialized FMU state of this FMU ({e})"))?;
    if env.format != FORMAT {
        return Err(format!(
            "unknown FMU state format \"{}\" (expected \"{FORMAT}\")",
            env.format
        ));
    }
    let expected = token::<M>(edition);
    if env.model_identifier != M::info().model_identifier || env.guid != expected {
        return Err(format!(
            "the FMU state belongs to {} {}, not to {} {expected}{}",
            env.model_identifier,
            env.guid,
            M::info().model_identifier,
            match edition {
                Edition::Fmi2 => "",
                Edition::Fmi3 => " (FMI 3.0)",
            }
        ));
    }
    if env.checksum != checksum(&env.snapshot) {
        return Err("the FMU state's checksum does not match its content (corrupted)".to_string());
    }
    // The checksum is over the parsed content, so a corruption that parses to the same content
    // (e.g. a flipped letter in the name of an optional field that was null, which serde then
    // ignores) would pass it. The buffer must be exactly what this FMU writes for that content.
    if serialize_state(&env.snapshot, edition) != bytes {
        return Err(
            "the FMU state's bytes differ from what this FMU writes for its content (corrupted)"
                .to_string(),
        );
    }
    check_snapshot(&env.snapshot, edition)?;
    Ok(env.snapshot)
}
