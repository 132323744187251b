//! Every criterion of a run from its channels ([`Channels`]), with the filters the standards
//! prescribe, as a [`Report`] and as JSON.
//!
//! | criterion | channel | filter |
//! |---|---|---|
//! | HIC15, HIC36 | head resultant acceleration | CFC 1000 |
//! | chest 3 ms clip | chest resultant acceleration | CFC 180 |
//! | Nij | neck axial force and moment | CFC 600 |
//! | OLC | vehicle velocity | CFC 180 |
//!
//! Times in the report are seconds after the first sample (the impact, in the study).

use crate::filter::{filter, sample_interval, Cfc};
use crate::{clip, hic, nij, olc, risk, Error, G0};
use serde_json::{json, Value};

/// The columns of a run's CSV the criteria read.
pub mod columns {
    pub const TIME: &str = "time";
    /// Resultant head (upper-body CG) acceleration, m/s².
    pub const HEAD: &str = "occupant.head_acceleration";
    /// Resultant chest (middle-body CG) acceleration, m/s².
    pub const CHEST: &str = "occupant.chest_acceleration";
    /// Neck axial force on the head-neck mass, N, tension positive.
    pub const NECK_FZ: &str = "occupant.neck_axial_force";
    /// Neck shear force on the head-neck mass, N.
    pub const NECK_FX: &str = "occupant.neck_shear_force";
    /// Neck (pivot-2 spring) moment, N m, flexion positive.
    pub const NECK_MY: &str = "occupant.neck_moment";
    /// Vehicle (CG) velocity, m/s.
    pub const VEHICLE_V: &str = "vehicle.v";
    /// Vehicle (CG) longitudinal acceleration, m/s².
    pub const VEHICLE_A: &str = "vehicle.a";
    /// Every channel [`super::Channels::from_table`] reads besides [`TIME`]: what a record
    /// needs for the criteria and the ISO-MME data set.
    pub const CHANNELS: [&str; 7] = [HEAD, CHEST, NECK_FZ, NECK_FX, NECK_MY, VEHICLE_V, VEHICLE_A];
}

/// The unfiltered channels of a run from time zero on, evenly sampled.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Channels {
    /// Times, s (time zero is the first).
    pub t: Vec<f64>,
    /// Head resultant acceleration, m/s².
    pub head: Vec<f64>,
    /// Chest resultant acceleration, m/s².
    pub chest: Vec<f64>,
    /// Neck axial force (N, tension positive) and moment (N m, flexion positive), if known.
    pub neck: Option<(Vec<f64>, Vec<f64>)>,
    /// Neck shear force, N, if known (exported, not a criterion's input).
    pub neck_shear: Option<Vec<f64>>,
    /// Vehicle velocity, m/s, if known.
    pub vehicle_v: Option<Vec<f64>>,
    /// Vehicle acceleration, m/s², if known (exported, not a criterion's input).
    pub vehicle_a: Option<Vec<f64>>,
}

impl Channels {
    /// The channels of a CSV table from time `t0` on (the first sample if `None`); the neck and
    /// vehicle columns are optional.
    pub fn from_table(tab: &crate::csv::Table, t0: Option<f64>) -> Result<Channels, Error> {
        let col = |name: &str| -> Result<&[f64], Error> {
            tab.column(name).ok_or_else(|| {
                Error::new(format!(
                    "no column {name} (the criteria need {}, {} and {}; found: {})",
                    columns::TIME,
                    columns::HEAD,
                    columns::CHEST,
                    tab.names.join(", ")
                ))
            })
        };
        let t = col(columns::TIME)?;
        let start = match t0 {
            None => 0,
            Some(t0) => t.iter().position(|&x| x >= t0 - 1e-9).ok_or_else(|| {
                Error::new(format!(
                    "--t0 {t0}: out of range: the file's times are [{}, {}] s",
                    t.first().copied().unwrap_or(f64::NAN),
                    t.last().copied().unwrap_or(f64::NAN)
                ))
            })?,
        };
        let cut = |x: &[f64]| x[start..].to_vec();
        let neck = match (tab.column(columns::NECK_FZ), tab.column(columns::NECK_MY)) {
            (Some(f), Some(m)) => Some((cut(f), cut(m))),
            _ => None,
        };
        Ok(Channels {
            t: cut(t),
            head: cut(col(columns::HEAD)?),
            chest: cut(col(columns::CHEST)?),
            neck,
            neck_shear: tab.column(columns::NECK_FX).map(cut),
            vehicle_v: tab.column(columns::VEHICLE_V).map(cut),
            vehicle_a: tab.column(columns::VEHICLE_A).map(cut),
        })
    }
}

/// Every criterion of a run.
#[derive(Clone, Debug, PartialEq)]
pub struct Report {
    /// Time zero (the first sample), s, and the sample interval, s.
    pub t0: f64,
    pub dt: f64,
    pub hic15: hic::Hic,
    pub hic36: hic::Hic,
    /// Cumulative 3 ms clip of the chest acceleration, g.
    pub chest_3ms: clip::Clip,
    /// Continuous 3 ms clip of the chest acceleration, g.
    pub chest_3ms_continuous: clip::Clip,
    /// Peak filtered head and chest acceleration, g, and their times.
    pub head_peak: (f64, f64),
    pub chest_peak: (f64, f64),
    pub nij: Option<nij::Nij>,
    pub olc: Option<Result<olc::Olc, Error>>,
    /// The channels were taken as given, not filtered here.
    pub prefiltered: bool,
}

fn peak(t: &[f64], x: &[f64]) -> (f64, f64) {
    x.iter()
        .zip(t)
        .fold((f64::NEG_INFINITY, f64::NAN), |b, (&v, &tt)| {
            if v > b.0 {
                (v, tt)
            } else {
                b
            }
        })
}

/// The filtered channels of a run (the ones the criteria are computed from).
#[derive(Clone, Debug, PartialEq)]
pub struct Filtered {
    /// Times after time zero, s.
    pub t: Vec<f64>,
    /// Head and chest acceleration, g.
    pub head_g: Vec<f64>,
    pub chest_g: Vec<f64>,
    pub neck: Option<(Vec<f64>, Vec<f64>)>,
    pub vehicle_v: Option<Vec<f64>>,
}

/// Filters the channels with the classes of the criteria (see the module table); with
/// `prefiltered` the channels are taken as they are (already filtered, e.g. a laboratory's CFC
/// channels), only converted to g.
pub fn filtered(ch: &Channels, prefiltered: bool) -> Result<(Filtered, f64), Error> {
    let dt = sample_interval(&ch.t, columns::TIME)?;
    let ctx = |name: &'static str| move |e: Error| Error::new(format!("{name}: {e}"));
    let filter = |x: &[f64], dt: f64, c: Cfc| {
        if prefiltered {
            Ok(x.to_vec())
        } else {
            filter(x, dt, c)
        }
    };
    let to_g = |x: Vec<f64>| x.into_iter().map(|v| v / G0).collect::<Vec<_>>();
    let head_g = to_g(filter(&ch.head, dt, Cfc::Cfc1000).map_err(ctx(columns::HEAD))?);
    let chest_g = to_g(filter(&ch.chest, dt, Cfc::Cfc180).map_err(ctx(columns::CHEST))?);
    let neck = match &ch.neck {
        Some((f, m)) => Some((
            filter(f, dt, Cfc::Cfc600).map_err(ctx(columns::NECK_FZ))?,
            filter(m, dt, Cfc::Cfc600).map_err(ctx(columns::NECK_MY))?,
        )),
        None => None,
    };
    let vehicle_v = match &ch.vehicle_v {
        Some(v) => Some(filter(v, dt, Cfc::Cfc180).map_err(ctx(columns::VEHICLE_V))?),
        None => None,
    };
    let t0 = ch.t[0];
    let t = ch.t.iter().map(|x| x - t0).collect();
    Ok((
        Filtered {
            t,
            head_g,
            chest_g,
            neck,
            vehicle_v,
        },
        dt,
    ))
}

/// Computes every criterion of `ch` from its channels filtered as the module table says.
pub fn evaluate(ch: &Channels) -> Result<Report, Error> {
    evaluate_with(ch, false)
}

/// [`evaluate`], or with `prefiltered` from the channels as they are (see [`filtered`]).
pub fn evaluate_with(ch: &Channels, prefiltered: bool) -> Result<Report, Error> {
    let (f, dt) = filtered(ch, prefiltered)?;
    let t = &f.t;
    let nij = match &f.neck {
        Some((fz, my)) => Some(nij::nij(t, fz, my, &nij::HYBRID_III_50TH)?),
        None => None,
    };
    Ok(Report {
        t0: ch.t[0],
        dt,
        hic15: hic::hic(t, &f.head_g, 0.015)?,
        hic36: hic::hic(t, &f.head_g, 0.036)?,
        chest_3ms: clip::cumulative(t, &f.chest_g, 0.003)?,
        chest_3ms_continuous: clip::continuous(t, &f.chest_g, 0.003)?,
        head_peak: peak(t, &f.head_g),
        chest_peak: peak(t, &f.chest_g),
        nij,
        olc: f.vehicle_v.as_ref().map(|v| olc::olc(t, v)),
        prefiltered,
    })
}

impl Report {
    /// The report as JSON: `hic15`, `hic36`, `chest_3ms_g`, `nij`, `olc_g` (each with its
    /// window or time), the peaks, the risks and the filters; a criterion whose channels are
    /// missing is `null`.
    pub fn to_json(&self) -> Value {
        let cfc = |c: &str| -> Value {
            if self.prefiltered {
                json!(format!("as given (prefiltered; the standard asks {c})"))
            } else {
                json!(c)
            }
        };
        let hic = |h: &hic::Hic| {
            json!({"value": h.value, "t1": h.t1, "t2": h.t2,
                   "channel": columns::HEAD, "filter": cfc("CFC 1000")})
        };
        let nij = self.nij.as_ref().map(|n| {
            let mut modes = serde_json::Map::new();
            for (m, p) in nij::Mode::ALL.iter().zip(&n.modes) {
                let time = if p.time.is_nan() {
                    Value::Null
                } else {
                    json!(p.time)
                };
                modes.insert(m.name().into(), json!({"value": p.value, "time": time}));
            }
            json!({
                "value": n.max.value, "time": n.max.time, "mode": n.mode.name(),
                "modes": modes,
                "channels": [columns::NECK_FZ, columns::NECK_MY], "filter": cfc("CFC 600"),
                "intercepts": "Hybrid III 50th male, FMVSS 208 S6.6(a): 6806 N tension, \
                    6160 N compression, 310 N m flexion, 135 N m extension",
                "note": "estimate: the neck is the pivot-2 spring of a 3-mass occupant model, \
                    not a dummy's upper-neck load cell",
                "risk_ais3plus": risk::nij_ais3(n.max.value),
            })
        });
        let olc = match &self.olc {
            None => Value::Null,
            Some(Ok(o)) => json!({"value": o.value_g, "t1": o.t1, "t2": o.t2,
                                  "channel": columns::VEHICLE_V, "filter": cfc("CFC 180")}),
            Some(Err(e)) => json!({"value": null, "error": e.0}),
        };
        json!({
            "t0_s": self.t0,
            "sample_interval_s": self.dt,
            "hic15": hic(&self.hic15),
            "hic36": hic(&self.hic36),
            "chest_3ms_g": {
                "value": self.chest_3ms.value, "t1": self.chest_3ms.t1, "t2": self.chest_3ms.t2,
                "definition": "cumulative (FMVSS 208 S6.3); t1, t2: first and last time above",
                "continuous": {"value": self.chest_3ms_continuous.value,
                               "t1": self.chest_3ms_continuous.t1,
                               "t2": self.chest_3ms_continuous.t2},
                "channel": columns::CHEST, "filter": cfc("CFC 180"),
            },
            "nij": nij,
            "olc_g": olc,
            "head_peak_g": {"value": self.head_peak.0, "time": self.head_peak.1},
            "chest_peak_g": {"value": self.chest_peak.0, "time": self.chest_peak.1},
            "risk": {
                "hic15_ais2plus": risk::hic15_ais2(self.hic15.value),
                "hic15_ais3plus": risk::hic15_ais3(self.hic15.value),
                "nij_ais3plus": self.nij.as_ref().map(|n| risk::nij_ais3(n.max.value)),
                "source": risk::SOURCE,
                "note": "an indication: curves fitted to dummy and cadaver tests",
            },
        })
    }
}

/// The ISO-MME channels of a run (from its time zero): the head and chest resultant
/// accelerations unfiltered and filtered as the criteria use them (CFC 1000, CFC 180), the neck
/// loads (CFC 600) and the vehicle's velocity and acceleration (unfiltered). Codes: ISO/TS 13499
/// RED B, test object 1 (the vehicle), position 1 (front left: the driver), dummy type H3 (the
/// criteria's intercepts; the occupant is a 3-mass model, the channel names say so).
pub fn isomme_channels(ch: &Channels) -> Result<Vec<crate::isomme::Channel>, Error> {
    let dt = sample_interval(&ch.t, columns::TIME)?;
    let mut out = Vec::new();
    let mut add =
        |code: &str, name: &str, source: &str, unit: &str, cfc: Option<Cfc>, x: &[f64]| {
            let data = match cfc {
                Some(c) => filter(x, dt, c).map_err(|e| Error::new(format!("{source}: {e}")))?,
                None => x.to_vec(),
            };
            out.push(crate::isomme::Channel {
                code: code.to_string(),
                name: name.to_string(),
                source: source.to_string(),
                unit: unit.to_string(),
                cfc,
                t0: 0.0,
                dt,
                data,
            });
            Ok::<(), Error>(())
        };
    let acc = "m/(s*s)";
    use columns::*;
    add(
        "11HEAD0000H3ACR0",
        "HEAD ACCELERATION RESULTANT (upper-body CG)",
        HEAD,
        acc,
        None,
        &ch.head,
    )?;
    add(
        "11HEAD0000H3ACRA",
        "HEAD ACCELERATION RESULTANT (upper-body CG)",
        HEAD,
        acc,
        Some(Cfc::Cfc1000),
        &ch.head,
    )?;
    add(
        "11CHST0000H3ACR0",
        "CHEST ACCELERATION RESULTANT (middle-body CG)",
        CHEST,
        acc,
        None,
        &ch.chest,
    )?;
    add(
        "11CHST0000H3ACRC",
        "CHEST ACCELERATION RESULTANT (middle-body CG)",
        CHEST,
        acc,
        Some(Cfc::Cfc180),
        &ch.chest,
    )?;
    if let Some((fz, my)) = &ch.neck {
        let est = "estimate: pivot 2 of the 3-mass model";
        add(
            "11NECKUP00H3FOZB",
            &format!("NECK AXIAL FORCE, tension positive ({est})"),
            NECK_FZ,
            "N",
            Some(Cfc::Cfc600),
            fz,
        )?;
        add(
            "11NECKUP00H3MOYB",
            &format!("NECK MOMENT, flexion positive ({est})"),
            NECK_MY,
            "Nm",
            Some(Cfc::Cfc600),
            my,
        )?;
        if let Some(fx) = &ch.neck_shear {
            add(
                "11NECKUP00H3FOXB",
                &format!("NECK SHEAR FORCE on the head, forward positive ({est})"),
                NECK_FX,
                "N",
                Some(Cfc::Cfc600),
                fx,
            )?;
        }
    }
    if let Some(v) = &ch.vehicle_v {
        add(
            "10VEHCCG0000VEX0",
            "VEHICLE VELOCITY X (CG)",
            VEHICLE_V,
            "m/s",
            None,
            v,
        )?;
    }
    if let Some(a) = &ch.vehicle_a {
        add(
            "10VEHCCG0000ACX0",
            "VEHICLE ACCELERATION X (CG)",
            VEHICLE_A,
            acc,
            None,
            a,
        )?;
    }
    Ok(out)
}
