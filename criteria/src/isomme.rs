//! Writes channels as an ISO-MME 1.6 data set (ISO/TS 13499, RED A 1.6): the folder
//! `<dir>/` holds `<id>.mme` (the test), `Channel/<id>.chn` (the channel list) and one file
//! `Channel/<id>.001`, `.002`, ... per channel: its header (name, ISO channel code, unit,
//! sampling interval, time of the first sample, CFC, ...) then one value a line.
//!
//! Lines are `Name of the field` padded to 28 characters, `:`, the value; a missing value is
//! `NOVALUE`. The channel codes are ISO/TS 13499 RED B codes of 16 characters: test object,
//! position, main location, three fine locations, physical dimension, direction, filter class
//! (`0` unfiltered, `A` CFC 1000, `B` CFC 600, `C` CFC 180, `D` CFC 60).

use crate::filter::Cfc;
use crate::Error;
use std::fmt::Write as _;
use std::path::Path;

/// One channel of the data set.
#[derive(Clone, Debug, PartialEq)]
pub struct Channel {
    /// ISO/TS 13499 channel code, 16 characters.
    pub code: String,
    /// Name of the channel (free text).
    pub name: String,
    /// Where the values come from (e.g. the model's variable name).
    pub source: String,
    /// Unit in ISO-MME spelling (`m/(s*s)`, `m/s`, `N`, `Nm`, `m`, `rad`).
    pub unit: String,
    /// The class the data is filtered with, `None` for unfiltered.
    pub cfc: Option<Cfc>,
    /// Time of the first sample (relative to time zero, the impact), s.
    pub t0: f64,
    /// Sampling interval, s.
    pub dt: f64,
    pub data: Vec<f64>,
}

/// The test of a data set.
#[derive(Clone, Debug, PartialEq)]
pub struct Test {
    /// Test number: the file stem (`<id>.mme`).
    pub id: String,
    pub title: String,
    /// Impact velocity of the vehicle, m/s.
    pub impact_velocity: f64,
    /// Vehicle mass, kg, if known.
    pub vehicle_mass: Option<f64>,
    /// Free text comment lines.
    pub comments: Vec<String>,
}

fn line(s: &mut String, name: &str, value: impl std::fmt::Display) {
    let _ = writeln!(s, "{name:<28}:{value}");
}

fn check_code(code: &str, cfc: Option<Cfc>) -> Result<(), Error> {
    if code.len() != 16 || !code.chars().all(|c| c.is_ascii_alphanumeric()) {
        return Err(Error::new(format!(
            "ISO-MME channel code \"{code}\": must be 16 letters or digits"
        )));
    }
    let want = cfc.map_or('0', Cfc::iso_letter);
    if !code.ends_with(want) {
        return Err(Error::new(format!(
            "ISO-MME channel code \"{code}\": its filter class must be {want} ({})",
            cfc.map_or("unfiltered".to_string(), Cfc::label)
        )));
    }
    Ok(())
}

/// Writes the data set of `test` with `channels` into `dir` (created; files in it replaced).
pub fn write(dir: &Path, test: &Test, channels: &[Channel]) -> Result<(), Error> {
    if test.id.is_empty()
        || !test
            .id
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_".contains(c))
    {
        return Err(Error::new(format!(
            "ISO-MME test number \"{}\": must be letters, digits, - or _",
            test.id
        )));
    }
    for c in channels {
        check_code(&c.code, c.cfc)?;
        if c.dt.is_nan()
            || c.dt <= 0.0
            || c.data.is_empty()
            || c.data.iter().any(|v| !v.is_finite())
        {
            return Err(Error::new(format!(
                "ISO-MME channel {}: needs a sampling interval > 0 (is {}) and finite values",
                c.code, c.dt
            )));
        }
    }
    let chdir = dir.join("Channel");
    std::fs::create_dir_all(&chdir).map_err(|e| io(&chdir, e))?;

    let mut mme = String::new();
    line(&mut mme, "Data format edition number", "1.6");
    line(
        &mut mme,
        "Laboratory name",
        "crash co-simulation FMUs project",
    );
    line(&mut mme, "Laboratory contact name", "NOVALUE");
    line(&mut mme, "Laboratory test ref. number", &test.id);
    line(&mut mme, "Customer name", "NOVALUE");
    line(&mut mme, "Customer test ref. number", "NOVALUE");
    line(&mut mme, "Title", &test.title);
    line(&mut mme, "Medium No./number of media", "1/1");
    line(&mut mme, "Type of the test", "FRONTAL");
    line(
        &mut mme,
        "Subtype of the test",
        "SIMULATION: FULL WIDTH RIGID BARRIER",
    );
    line(&mut mme, "Regulation", "NOVALUE");
    line(&mut mme, "Number of test objects", 2);
    line(
        &mut mme,
        "Name of test object 1",
        "vehicle (2-axle pitch-plane model)",
    );
    line(
        &mut mme,
        "Velocity test object 1",
        format!("{:?}", test.impact_velocity),
    );
    line(
        &mut mme,
        "Mass test object 1",
        test.vehicle_mass
            .map_or("NOVALUE".to_string(), |m| format!("{m:?}")),
    );
    line(&mut mme, "Driver position object 1", 1);
    line(&mut mme, "Impact side test object 1", "FR");
    line(&mut mme, "Type of test object 1", "VEHICLE");
    line(&mut mme, "Name of test object 2", "rigid barrier");
    line(&mut mme, "Type of test object 2", "BARRIER");
    line(
        &mut mme,
        "Comments",
        "simulated: occupant = 3-mass model, not a dummy (neck channels are estimates)",
    );
    for c in &test.comments {
        line(&mut mme, "Comments", c);
    }
    let p = dir.join(format!("{}.mme", test.id));
    std::fs::write(&p, mme).map_err(|e| io(&p, e))?;

    let mut chn = String::new();
    line(&mut chn, "Instrumentation standard", "ISO 6487");
    line(&mut chn, "Number of channels", channels.len());
    for (i, c) in channels.iter().enumerate() {
        line(
            &mut chn,
            &format!("Name of channel {:03}", i + 1),
            format!("{} / {}", c.code, c.name),
        );
    }
    let p = chdir.join(format!("{}.chn", test.id));
    std::fs::write(&p, chn).map_err(|e| io(&p, e))?;

    for (i, c) in channels.iter().enumerate() {
        let mut s = String::with_capacity(24 * c.data.len() + 1024);
        let (max, tmax, min, tmin) = extremes(c);
        line(&mut s, "Name of the channel", &c.name);
        line(&mut s, "Laboratory channel code", &c.source);
        line(&mut s, "Customer channel code", "NOVALUE");
        line(&mut s, "Channel code", &c.code);
        line(&mut s, "Unit", &c.unit);
        line(&mut s, "Reference system", "NOVALUE");
        line(&mut s, "Transducer type", "SIMULATION");
        line(&mut s, "Pre-filter type", "NOVALUE");
        line(&mut s, "Cut off frequency", "NOVALUE");
        line(&mut s, "Channel amplitude class", "NOVALUE");
        line(&mut s, "Sampling interval", format!("{:?}", c.dt));
        line(&mut s, "Bit resolution", 64);
        line(&mut s, "Time of first sample", format!("{:?}", c.t0));
        line(&mut s, "Number of samples", c.data.len());
        line(&mut s, "Reference channel", "implicit");
        line(&mut s, "Data source", "calculation");
        line(
            &mut s,
            "Channel frequency class",
            c.cfc
                .map_or("NOVALUE".to_string(), |f| format!("{}", f.class())),
        );
        line(&mut s, "Data status", "OK");
        line(&mut s, "First global maximum value", format!("{max:?}"));
        line(&mut s, "Time of maximum value", format!("{tmax:?}"));
        line(&mut s, "First global minimum value", format!("{min:?}"));
        line(&mut s, "Time of minimum value", format!("{tmin:?}"));
        let mut num = crate::text::Number::new();
        for &v in &c.data {
            s.push_str(num.debug(v));
            s.push('\n');
        }
        let p = chdir.join(format!("{}.{:03}", test.id, i + 1));
        std::fs::write(&p, s).map_err(|e| io(&p, e))?;
    }
    Ok(())
}

fn io(p: &Path, e: std::io::Error) -> Error {
    Error::new(format!("{}: {e}", p.display()))
}

fn extremes(c: &Channel) -> (f64, f64, f64, f64) {
    let (mut max, mut tmax, mut min, mut tmin) = (c.data[0], c.t0, c.data[0], c.t0);
    for (k, &v) in c.data.iter().enumerate() {
        let t = c.t0 + k as f64 * c.dt;
        if v > max {
            max = v;
            tmax = t;
        }
        if v < min {
            min = v;
            tmin = t;
        }
    }
    (max, tmax, min, tmin)
}
