//! The J211 filter against its response corridor (a stepped sine sweep) and its phaselessness.

use criteria::filter::{filter, Cfc};
use std::f64::consts::PI;

/// Gain (dB) and phase (rad) of the filtered sine of frequency `f` sampled at `fs`, measured by
/// a least-squares fit over a whole number of periods in the middle of the record.
fn response(cfc: Cfc, f: f64, fs: f64) -> (f64, f64) {
    let dt = 1.0 / fs;
    let dur = (40.0 / f).max(0.05);
    let n = (dur * fs) as usize;
    let x: Vec<f64> = (0..n)
        .map(|k| (2.0 * PI * f * k as f64 * dt).sin())
        .collect();
    let y = filter(&x, dt, cfc).unwrap();
    let per = fs / f;
    let periods = ((n as f64 / 2.0) / per).floor().max(1.0);
    let m = (periods * per).round() as usize;
    let k0 = n / 4;
    // least squares y ≈ s·sin(w) + c·cos(w)
    let (mut ss, mut sc, mut cc, mut ys, mut yc) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for (k, yk) in y.iter().enumerate().skip(k0).take(m) {
        let (sn, cs) = (2.0 * PI * f * k as f64 * dt).sin_cos();
        ss += sn * sn;
        sc += sn * cs;
        cc += cs * cs;
        ys += yk * sn;
        yc += yk * cs;
    }
    let det = ss * cc - sc * sc;
    let s = (ys * cc - yc * sc) / det;
    let c = (yc * ss - ys * sc) / det;
    (20.0 * c.hypot(s).log10(), c.atan2(s))
}

/// The corridor of SAE J211-1 / ISO 6487 (bounds a, b, c, d): ±0.5 dB up to F_H; at F_H
/// +0.5/−1 dB, at F_N +0.5/−4 dB (the lower bound linear in log f between them); above F_N the
/// upper bound falls at 9 dB per octave and the lower bound is open.
fn corridor(cfc: Cfc, f: f64) -> (f64, f64) {
    let (fh, fn_) = (cfc.f_h(), cfc.f_n());
    let upper = if f <= fn_ {
        0.5
    } else {
        0.5 - 9.0 * (f / fn_).log2()
    };
    let lower = if f <= fh {
        -0.5
    } else if f <= fn_ {
        -1.0 - 3.0 * (f / fh).ln() / (fn_ / fh).ln()
    } else {
        f64::NEG_INFINITY
    };
    (lower, upper)
}

#[test]
fn a_sine_sweep_stays_inside_the_cfc_corridors() {
    for cfc in Cfc::ALL {
        for fs in [10_000.0, 50_000.0] {
            let mut f = 5.0;
            let mut checked = 0;
            while f < (4.0 * cfc.f_n()).min(0.45 * fs) {
                let (g, _) = response(cfc, f, fs);
                let (lo, hi) = corridor(cfc, f);
                assert!(
                    g >= lo && g <= hi,
                    "{} at {fs} Hz sampling: gain {g:.3} dB at {f:.1} Hz outside [{lo:.2}, {hi:.2}]",
                    cfc.label()
                );
                checked += 1;
                f *= 1.15;
            }
            for f in [cfc.f_h(), cfc.f_n()] {
                let (g, _) = response(cfc, f, fs);
                let (lo, hi) = corridor(cfc, f);
                assert!(g >= lo && g <= hi, "{} at {f} Hz: {g} dB", cfc.label());
            }
            assert!(checked > 20);
        }
    }
}

#[test]
fn the_filter_is_phaseless() {
    // sines: no phase shift wherever the gain is measurable
    for cfc in Cfc::ALL {
        let mut f = 5.0;
        while f < 2.0 * cfc.f_n() {
            let (g, ph) = response(cfc, f, 10_000.0);
            assert!(
                ph.abs() < 1e-6,
                "{} at {f} Hz: phase {ph} rad ({g} dB)",
                cfc.label()
            );
            f *= 1.3;
        }
    }
    // a symmetric pulse keeps its peak where it was, and filtering commutes with time reversal
    let dt = 1e-4;
    let n = 2001;
    let x: Vec<f64> = (0..n)
        .map(|k| {
            let t = (k as f64 - 1000.0) * dt;
            100.0 * (-(t / 0.004).powi(2)).exp()
        })
        .collect();
    for cfc in Cfc::ALL {
        let y = filter(&x, dt, cfc).unwrap();
        let imax = (0..n).max_by(|&a, &b| y[a].total_cmp(&y[b])).unwrap();
        assert_eq!(imax, 1000, "{}", cfc.label());
        for k in 0..n {
            assert!(
                (y[k] - y[n - 1 - k]).abs() < 1e-9 * 100.0,
                "{} not symmetric at {k}: {} vs {}",
                cfc.label(),
                y[k],
                y[n - 1 - k]
            );
        }
    }
}
