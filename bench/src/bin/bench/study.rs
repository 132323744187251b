//! Sections 3-4: the whole study, co-simulated by the Rust master (FMUs via the C ABI) against
//! the monolithic in-process master, as alternating runs.

use crate::report::{format_time, row_ratio, row_time, TIME_HEAD};
use crate::{err, Res};
use bench::mono::{self, Mono, Work};
use bench::stats::Summary;
use crashsim::engine::{Fmus, Plan};
use crashsim::study::scenario;
use crashsim::study::{self, Outcome};
use std::fmt::Write as _;
use std::time::Instant;

pub struct StudyResult {
    pub cosim: Summary,
    pub mono: Summary,
    pub ratio: Summary,
    pub work: Work,
    pub outcomes: Vec<Outcome>,
    pub identical: bool,
}

pub fn section_study(md: &mut String, plan: &Plan, m: &Mono, runs: usize) -> Res<StudyResult> {
    let res = measure_study(plan, m, runs)?;
    write_study(md, &res);
    Ok(res)
}

/// `runs` pairs of whole studies (which side goes first alternates); the outcomes of the last.
fn measure_study(plan: &Plan, m: &Mono, runs: usize) -> Res<StudyResult> {
    let paper = scenario::paper();
    let cosim_study = || -> Res<Vec<Outcome>> {
        paper
            .iter()
            .map(|s| study::run(plan, s, &mut Fmus, study::Record::Peaks))
            .collect()
    };
    let mono_study = || -> Res<(Vec<Outcome>, Work)> {
        let mut w = Work::default();
        let o = paper
            .iter()
            .map(|s| mono::run_scenario(m, plan, s, &mut w))
            .collect::<Res<Vec<_>>>()?;
        Ok((o, w))
    };
    // Warm-up: the validation scenario on each side.
    study::run(plan, &paper[0], &mut Fmus, study::Record::Peaks)?;
    mono::run_scenario(m, plan, &paper[0], &mut Work::default())?;
    let time_a = || -> Res<(f64, Vec<Outcome>)> {
        let t0 = Instant::now();
        let o = cosim_study()?;
        let dt = t0.elapsed().as_secs_f64();
        Ok((dt, o))
    };
    let time_b = || -> Res<(f64, (Vec<Outcome>, Work))> {
        let t0 = Instant::now();
        let o = mono_study()?;
        let dt = t0.elapsed().as_secs_f64();
        Ok((dt, o))
    };
    let (mut xa, mut xb, mut r) = (Vec::new(), Vec::new(), Vec::new());
    let mut last = None;
    for k in 0..runs {
        let ((ta, co), (tb, mo)) = if k % 2 == 0 {
            let a = time_a()?;
            (a, time_b()?)
        } else {
            let b = time_b()?;
            (time_a()?, b)
        };
        xa.push(ta);
        xb.push(tb);
        r.push(ta / tb);
        last = Some((co, mo));
    }
    let Some((co, (mo, w))) = last else {
        return Err(err("no study runs"));
    };
    let identical = co.iter().zip(&mo).all(|(a, b)| {
        a.resolved == b.resolved
            && a.peaks.iter().zip(&b.peaks).all(|(x, y)| {
                x.1.value.to_bits() == y.1.value.to_bits()
                    && x.1.time.to_bits() == y.1.time.to_bits()
            })
            && a.energy_residual.to_bits() == b.energy_residual.to_bits()
    });
    Ok(StudyResult {
        cosim: Summary::of(&xa),
        mono: Summary::of(&xb),
        ratio: Summary::of(&r),
        work: w,
        outcomes: co,
        identical,
    })
}

fn write_study(md: &mut String, res: &StudyResult) {
    md.push_str("## 3-4. The whole study: Rust co-simulation master vs monolithic in-process\n\n");
    let _ = writeln!(
        md,
        "Validation + cases 1-5 with their initial-speed searches, one thread, CSV off \
         (`study::run(plan, s, &mut Fmus, Record::Peaks)`). The study is {} co-simulation runs, \
         {:.1} s simulated, {} communication steps of 1 ms (counted by the monolithic \
         master, which makes the same runs). Runs alternate co-simulation / monolithic.\n",
        res.work.runs, res.work.simulated_s, res.work.steps
    );
    md.push_str(TIME_HEAD);
    row_time(
        md,
        "study, co-simulated (`crashsim::study::run`, FMUs via C ABI)",
        &res.cosim,
    );
    row_time(
        md,
        "study, monolithic (`bench::mono`, model types in-process)",
        &res.mono,
    );
    let per = |s: &Summary| s.median / res.work.steps as f64;
    let _ = writeln!(
        md,
        "| per communication step (3 components): co-simulated | {} | | | | |\n| per communication step: monolithic | {} | | | | |",
        format_time(per(&res.cosim)),
        format_time(per(&res.mono))
    );
    md.push('\n');
    md.push_str("| ratio | median | spread | min | max | pairs |\n|---|---|---|---|---|---|\n");
    row_ratio(md, "co-simulated study / monolithic study", &res.ratio);
    let _ = writeln!(
        md,
        "\nSame results: the monolithic study gives {} resolved speeds, barriers, peaks and \
         residuals as the co-simulation (bit-identical; `bench/tests/mono_matches_cosim.rs` \
         asserts it row by row).\n",
        if res.identical {
            "the SAME"
        } else {
            "DIFFERENT"
        }
    );
}
