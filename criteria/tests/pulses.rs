//! The criteria on synthetic pulses with known answers, against exact brute-force computations:
//! HIC over every window of a fine grid with the pulse's exact integral; the 3 ms clip from the
//! exact time above a level; Nij on force/moment pairs of each mode; OLC of a constant
//! deceleration in closed form.

use criteria::{clip, hic, nij, olc, G0};
use std::f64::consts::PI;

/// A pulse: its value (g) and its exact integral from 0 (g s).
struct Pulse {
    a: Box<dyn Fn(f64) -> f64>,
    int: Box<dyn Fn(f64) -> f64>,
    end: f64,
}

fn half_sine(amp: f64, start: f64, dur: f64) -> (impl Fn(f64) -> f64, impl Fn(f64) -> f64) {
    let a = move |t: f64| {
        if t > start && t < start + dur {
            amp * (PI * (t - start) / dur).sin()
        } else {
            0.0
        }
    };
    let int = move |t: f64| {
        let s = (t - start).clamp(0.0, dur);
        amp * dur / PI * (1.0 - (PI * s / dur).cos())
    };
    (a, int)
}

fn half_sine_pulse(amp: f64, dur: f64) -> Pulse {
    let (a, int) = half_sine(amp, 0.002, dur);
    Pulse {
        a: Box::new(a),
        int: Box::new(int),
        end: dur + 0.006,
    }
}

/// A 60 ms, 40 g half-sine with a 2 ms, 150 g half-sine spike on it at 30 ms.
fn spike_pulse() -> Pulse {
    let (a1, i1) = half_sine(40.0, 0.002, 0.060);
    let (a2, i2) = half_sine(150.0, 0.031, 0.002);
    Pulse {
        a: Box::new(move |t| a1(t) + a2(t)),
        int: Box::new(move |t| i1(t) + i2(t)),
        end: 0.066,
    }
}

/// A plateau: 2 ms ramp to 80 g, 20 ms at 80 g, 2 ms ramp down (starting at 2 ms).
fn plateau_pulse() -> Pulse {
    let (t0, r, p, h) = (0.002, 0.002, 0.020, 80.0);
    let a = move |t: f64| {
        let s = t - t0;
        if s <= 0.0 || s >= 2.0 * r + p {
            0.0
        } else if s < r {
            h * s / r
        } else if s <= r + p {
            h
        } else {
            h * (2.0 * r + p - s) / r
        }
    };
    let int = move |t: f64| {
        let s = (t - t0).clamp(0.0, 2.0 * r + p);
        if s < r {
            0.5 * h * s * s / r
        } else if s <= r + p {
            0.5 * h * r + h * (s - r)
        } else {
            let u = 2.0 * r + p - s;
            h * (r + p) - 0.5 * h * u * u / r
        }
    };
    Pulse {
        a: Box::new(a),
        int: Box::new(int),
        end: 0.030,
    }
}

fn rectangle_pulse(amp: f64, dur: f64) -> Pulse {
    let t0 = 0.002;
    Pulse {
        a: Box::new(move |t| if t >= t0 && t <= t0 + dur { amp } else { 0.0 }),
        int: Box::new(move |t| amp * (t - t0).clamp(0.0, dur)),
        end: dur + 0.006,
    }
}

/// Samples of the pulse every `dt`.
fn sample(p: &Pulse, dt: f64) -> (Vec<f64>, Vec<f64>) {
    let n = (p.end / dt).round() as usize + 1;
    let t: Vec<f64> = (0..n).map(|k| k as f64 * dt).collect();
    let a = t.iter().map(|&x| (p.a)(x)).collect();
    (t, a)
}

/// HIC by brute force: every window with ends on a grid of `h`, the pulse's exact integral.
fn brute_hic(p: &Pulse, max_window: f64, h: f64) -> f64 {
    let n = (p.end / h).round() as usize + 1;
    let w = (max_window / h).round() as usize;
    let ints: Vec<f64> = (0..n).map(|k| (p.int)(k as f64 * h)).collect();
    let mut best = 0.0f64;
    for i in 0..n {
        for j in i + 1..n.min(i + w + 1) {
            let d = (j - i) as f64 * h;
            let int = ints[j] - ints[i];
            if int > 0.0 {
                best = best.max(d * (int / d).powf(2.5));
            }
        }
    }
    best
}

/// The 3 ms clip by brute force: time above a level counted on a grid of `h`, bisection on
/// the level.
fn brute_clip(p: &Pulse, dur: f64, h: f64, continuous: bool) -> f64 {
    let n = (p.end / h).round() as usize + 1;
    let a: Vec<f64> = (0..n).map(|k| (p.a)(k as f64 * h)).collect();
    let measure = |level: f64| -> f64 {
        let (mut run, mut best, mut total) = (0usize, 0usize, 0usize);
        for &v in &a {
            if v >= level {
                run += 1;
                total += 1;
                best = best.max(run);
            } else {
                run = 0;
            }
        }
        (if continuous { best } else { total }) as f64 * h
    };
    let (mut lo, mut hi) = (0.0, a.iter().copied().fold(0.0, f64::max));
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if measure(m) >= dur {
            lo = m;
        } else {
            hi = m;
        }
    }
    lo
}

fn close(ours: f64, exact: f64, rel: f64, what: &str) {
    assert!(
        (ours - exact).abs() <= rel * exact.abs(),
        "{what}: ours {ours}, exact {exact} (off by {:.4} %)",
        100.0 * (ours / exact - 1.0)
    );
}

#[test]
fn hic_matches_brute_force_on_every_pulse() {
    let cases: Vec<(&str, Pulse)> = vec![
        ("half-sine 5 ms 100 g", half_sine_pulse(100.0, 0.005)),
        ("half-sine 30 ms 60 g", half_sine_pulse(60.0, 0.030)),
        ("spike on a long pulse", spike_pulse()),
        ("plateau", plateau_pulse()),
    ];
    for (name, p) in &cases {
        let (t, a) = sample(p, 1e-4);
        for w in [0.015, 0.036] {
            let ours = hic::hic(&t, &a, w).unwrap();
            let exact = brute_hic(p, w, 1e-5);
            close(ours.value, exact, 0.005, &format!("{name}, HIC{}", w * 1e3));
            assert!(ours.t2 - ours.t1 <= w * (1.0 + 1e-9) && ours.t2 > ours.t1);
        }
    }
}

#[test]
fn hic_known_values_and_where_a_full_window_search_goes_wrong() {
    // rectangle 5 ms at 100 g: HIC = 0.005 · 100^2.5 = 500 for any window limit above 5 ms (a
    // jump: its samples rise over one sample interval, so it is sampled at 100 kHz here; at
    // 10 kHz the piecewise-linear signal through its samples has HIC 504)
    let p = rectangle_pulse(100.0, 0.005);
    let (t, a) = sample(&p, 1e-5);
    let h = hic::hic(&t, &a, 0.015).unwrap();
    close(h.value, 500.0, 0.005, "rectangle HIC15");
    assert!(
        (h.t1 - 0.002).abs() < 2e-4 && (h.t2 - 0.007).abs() < 2e-4,
        "{h:?}"
    );
    // half-sine 5 ms at 100 g: 207
    let p = half_sine_pulse(100.0, 0.005);
    let (t, a) = sample(&p, 1e-4);
    let h = hic::hic(&t, &a, 0.015).unwrap();
    assert!((h.value - 207.0).abs() < 1.0, "{h:?}");
    // the value of only the longest windows (15 ms from each sample) is far lower
    let pwl_full: f64 = (0..t.len())
        .filter_map(|i| {
            let j = t.iter().position(|&x| x >= t[i] + 0.015 - 1e-12)?;
            let int: f64 = (i..j)
                .map(|k| 0.5 * (a[k] + a[k + 1]) * (t[k + 1] - t[k]))
                .sum();
            let d = t[j] - t[i];
            Some(d * (int / d).powf(2.5))
        })
        .fold(0.0, f64::max);
    assert!(pwl_full < 0.2 * h.value, "{pwl_full} vs {}", h.value);
    // the spike case: the best window is a short one on the spike (31 to 33 ms), not a 15 ms one
    let p = spike_pulse();
    let (t, a) = sample(&p, 1e-4);
    let h15 = hic::hic(&t, &a, 0.015).unwrap();
    assert!(h15.t1 > 0.031 && h15.t2 < 0.033, "{h15:?}");
    // bad input
    assert!(hic::hic(&t, &a, 0.0).unwrap_err().0.contains("window 0 s"));
    assert!(hic::hic(&[0.0, 0.0], &[1.0, 1.0], 0.015).is_err());
    assert_eq!(hic::hic(&t, &vec![0.0; t.len()], 0.015).unwrap().value, 0.0);
}

#[test]
fn three_ms_clip_matches_brute_force_and_closed_forms() {
    // one half-sine hump: both definitions give A sin(π (D − 3 ms) / (2 D))
    let (amp, dur) = (60.0, 0.012);
    let p = half_sine_pulse(amp, dur);
    let (t, a) = sample(&p, 1e-4);
    let exact = amp * (PI * (dur - 0.003) / (2.0 * dur)).sin();
    for c in [
        clip::cumulative(&t, &a, 0.003).unwrap(),
        clip::continuous(&t, &a, 0.003).unwrap(),
    ] {
        close(c.value, exact, 0.005, "half-sine clip");
    }
    // plateau: its level
    let p = plateau_pulse();
    let (t, a) = sample(&p, 1e-4);
    close(
        clip::cumulative(&t, &a, 0.003).unwrap().value,
        80.0,
        1e-9,
        "plateau",
    );
    // two 2 ms humps of 100 g on a 20 g base, 5 ms apart: cumulative 20 + 80 sin(π/8)
    // (each hump above the level for 1.5 ms), continuous the base
    let (h1, i1) = half_sine(80.0, 0.004, 0.002);
    let (h2, i2) = half_sine(80.0, 0.011, 0.002);
    let two = Pulse {
        a: Box::new(move |t| {
            if t > 0.001 && t < 0.019 {
                20.0 + h1(t) + h2(t)
            } else {
                0.0
            }
        }),
        int: Box::new(move |t| i1(t) + i2(t)),
        end: 0.020,
    };
    let (t, a) = sample(&two, 1e-4);
    let cum = clip::cumulative(&t, &a, 0.003).unwrap();
    let con = clip::continuous(&t, &a, 0.003).unwrap();
    close(
        cum.value,
        20.0 + 80.0 * (PI / 8.0).sin(),
        0.005,
        "two humps, cumulative",
    );
    close(
        cum.value,
        brute_clip(&two, 0.003, 1e-6, false),
        0.005,
        "two humps brute",
    );
    close(con.value, 20.0, 0.005, "two humps, continuous");
    close(
        con.value,
        brute_clip(&two, 0.003, 1e-6, true),
        0.005,
        "two humps brute cont",
    );
    assert!(cum.t1 > 0.004 && cum.t2 < 0.013, "{cum:?}");
    // every pulse against brute force
    for (name, p) in [
        ("spike", spike_pulse()),
        ("plateau", plateau_pulse()),
        ("half-sine", half_sine_pulse(100.0, 0.005)),
    ] {
        let (t, a) = sample(&p, 1e-4);
        for cont in [false, true] {
            let ours = if cont {
                clip::continuous(&t, &a, 0.003)
            } else {
                clip::cumulative(&t, &a, 0.003)
            }
            .unwrap();
            close(ours.value, brute_clip(&p, 0.003, 1e-6, cont), 0.005, name);
        }
    }
    assert!(clip::cumulative(&t, &a, 1.0)
        .unwrap_err()
        .0
        .contains("out of range"));
}

#[test]
fn nij_over_all_four_modes() {
    let c = nij::HYBRID_III_50TH;
    // one load per mode, each at half of both intercepts: Nij = 1
    let loads = [
        (3403.0, -67.5, "NTE"),
        (3403.0, 155.0, "NTF"),
        (-3080.0, -67.5, "NCE"),
        (-3080.0, 155.0, "NCF"),
    ];
    for (fz, my, m) in loads {
        assert!((nij::value(fz, my, &c) - 1.0).abs() < 1e-12, "{m}");
        assert_eq!(nij::Mode::of(fz, my).name(), m);
    }
    // a history that visits every mode with different peaks
    let t = [0.0, 0.001, 0.002, 0.003, 0.004, 0.005, 0.006, 0.007];
    let fz = [
        0.0,
        6806.0 * 0.2,
        6806.0 * 0.1,
        -6160.0 * 0.3,
        -6160.0 * 0.5,
        680.6,
        -616.0,
        0.0,
    ];
    let my = [
        0.0,
        -135.0 * 0.3,
        310.0 * 0.4,
        -135.0 * 0.1,
        310.0 * 0.6,
        31.0,
        -13.5,
        0.0,
    ];
    let r = nij::nij(&t, &fz, &my, &c).unwrap();
    let want = [(0.5, 0.001), (0.5, 0.002), (0.4, 0.003), (1.1, 0.004)];
    for (k, (v, tt)) in want.iter().enumerate() {
        assert!(
            (r.modes[k].value - v).abs() < 1e-12,
            "{:?} {:?}",
            nij::Mode::ALL[k],
            r.modes[k]
        );
        assert_eq!(r.modes[k].time, *tt);
    }
    assert_eq!(r.mode, nij::Mode::Ncf);
    assert!((r.max.value - 1.1).abs() < 1e-12 && r.max.time == 0.004);
    let bad = nij::Intercepts { tension: 0.0, ..c };
    assert!(nij::nij(&t, &fz, &my, &bad)
        .unwrap_err()
        .0
        .contains("tension intercept 0"));
}

#[test]
fn olc_of_a_constant_deceleration() {
    // v = v0 − D t: s = D t²/2 reaches 65 mm at t1 = sqrt(2 · 0.065 / D); the virtual occupant's
    // travel D t2 t1 / 2 reaches 0.3 m at t2 = 0.6 / (D t1); OLC = D t2 / (t2 − t1).
    let (v0, d) = (15.0, 150.0);
    let dt = 1e-4;
    let t: Vec<f64> = (0..3000).map(|k| k as f64 * dt).collect();
    let v: Vec<f64> = t.iter().map(|x| v0 - d * x).collect();
    let r = olc::olc(&t, &v).unwrap();
    let t1 = (2.0 * 0.065 / d).sqrt();
    let t2 = 0.6 / (d * t1);
    close(r.t1, t1, 1e-9, "OLC t1");
    close(r.t2, t2, 1e-9, "OLC t2");
    close(r.value_g, d * t2 / (t2 - t1) / G0, 1e-9, "OLC");
    // no deceleration: no OLC, and the message says why
    let e = olc::olc(&t, &vec![v0; t.len()]).unwrap_err();
    assert!(e.0.contains("free flight"), "{e}");
}
