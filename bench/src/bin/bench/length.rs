//! Section 5b: cost and peak memory as the simulated time grows, one child process of this
//! binary per run (`bench --child-length ...`, see [`child_main`]).

use crate::report::format_time;
use crate::study::StudyResult;
use crate::{err, Res};
use bench::stats::Summary;
use crashsim::engine::{self as cosim, Fmus, Refinement, Settings};
use crashsim::study::scenario;
use crashsim::study::{self, Outcome};
use std::fmt::Write as _;
use std::io::Write as _;
use std::time::Instant;

/// This process's peak resident set size, kB (`VmHWM` in /proc/self/status; 0 if unknown).
fn vm_hwm_kb() -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

/// What one child reported.
struct Child {
    secs: f64,
    hwm_kb: u64,
    subnormal: u64,
    segs: Vec<f64>,
}

/// The child: `bench --child-length L --v0 V --barrier B --case K` runs paper scenario K for L s
/// of simulated time and prints one `RESULT` line (wall seconds, peak RSS, subnormal outputs, the
/// wall time of each 0.5 s segment).
pub fn child_main(args: &[String]) -> Res<()> {
    let get = |k: &str| -> f64 {
        args.iter()
            .position(|a| a == k)
            .and_then(|i| args.get(i + 1))
            .and_then(|v| v.parse().ok())
            .unwrap_or(f64::NAN)
    };
    let (len, v0, barrier, case) = (
        get("--child-length"),
        get("--v0"),
        get("--barrier"),
        get("--case"),
    );
    let (_system, plan) = bench::load_study()?;
    let mut sc = scenario::paper()[case as usize].clone();
    sc.after_impact = (len - sc.precrash_time).max(0.0);
    let ov = study::overrides(&plan, &sc, v0, barrier)?;
    let settings = Settings {
        start: 0.0,
        stop: len,
        step: sc.communication_step,
        input_derivatives: true,
    };
    // Stream every row as CSV text, as `crashsim study` writes it, to /dev/null.
    let mut w = std::io::BufWriter::new(std::fs::File::create("/dev/null")?);
    let mut line = String::new();
    let mut num = criteria::text::Number::new();
    let mut subnormal = 0u64;
    let mut segs = Vec::new();
    let mut next_seg = 0.5;
    let t0 = Instant::now();
    let mut t_seg = t0;
    cosim::run(
        &plan,
        &ov,
        settings,
        Refinement::None,
        &mut Fmus,
        &mut |tt, row| {
            line.clear();
            line.push_str(num.debug(tt));
            for &v in row {
                if v.is_subnormal() {
                    subnormal += 1;
                }
                line.push(',');
                line.push_str(num.debug(v));
            }
            line.push('\n');
            w.write_all(line.as_bytes())?;
            if tt >= next_seg - 1e-9 {
                segs.push(t_seg.elapsed().as_secs_f64());
                t_seg = Instant::now();
                next_seg += 0.5;
            }
            Ok(())
        },
    )?;
    w.flush()?;
    let secs = t0.elapsed().as_secs_f64();
    let seg_text: Vec<String> = segs.iter().map(|s| format!("{s:.5}")).collect();
    println!(
        "RESULT len={len} secs={secs} hwm_kb={} subnormal={subnormal} segs={}",
        vm_hwm_kb(),
        seg_text.join(",")
    );
    Ok(())
}

/// Runs one child for `len` s of the scenario of `o` with its resolved start values.
fn run_child(len: f64, o: &Outcome) -> Res<Child> {
    let exe = std::env::current_exe()?;
    let case_index = scenario::paper()
        .iter()
        .position(|s| s.id == o.scenario.id)
        .unwrap_or(2);
    let out = std::process::Command::new(exe)
        .args([
            "--child-length",
            &len.to_string(),
            "--v0",
            &format!("{:?}", o.resolved.v0),
            "--barrier",
            &format!("{:?}", o.resolved.barrier_distance),
            "--case",
            &case_index.to_string(),
        ])
        .output()?;
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text
        .lines()
        .find(|l| l.starts_with("RESULT "))
        .ok_or_else(|| {
            err(format!(
                "child failed: {}",
                String::from_utf8_lossy(&out.stderr)
            ))
        })?;
    let field = |k: &str| {
        line.split_whitespace()
            .find_map(|f| f.strip_prefix(&format!("{k}=")))
            .unwrap_or("")
            .to_string()
    };
    Ok(Child {
        secs: field("secs").parse().map_err(err)?,
        hwm_kb: field("hwm_kb").parse().map_err(err)?,
        subnormal: field("subnormal").parse().map_err(err)?,
        segs: field("segs")
            .split(',')
            .filter_map(|s| s.parse().ok())
            .collect(),
    })
}

pub fn section_length(md: &mut String, study: &StudyResult, reps: usize) -> Res<(f64, f64)> {
    let case2 = study
        .outcomes
        .iter()
        .find(|o| o.scenario.id == "case2")
        .ok_or_else(|| err("no case2"))?;
    md.push_str("## 5b. Cost and memory as the simulated time grows\n\n");
    let _ = writeln!(
        md,
        "Case 2 (ABS) with its resolved v0 = {:.4} m/s and barrier (impact at 1.5 s), run by \
         `crashsim::engine::run` for 0.5, 0.8, 2 and 8 s of simulated time in a child process per \
         run (`bench --child-length`), every row streamed as CSV text to /dev/null. Peak RSS is the \
         child's `VmHWM` from /proc/self/status at the end. {reps} children per length.\n",
        case2.resolved.v0
    );
    md.push_str("| simulated | wall (median) | spread | per simulated second | peak RSS (VmHWM) | subnormal outputs |\n|---|---|---|---|---|---|\n");
    let mut by_len = Vec::new();
    for len in [0.5, 0.8, 2.0, 8.0] {
        let kids: Vec<Child> = (0..reps)
            .map(|_| run_child(len, case2))
            .collect::<Res<_>>()?;
        let s = Summary::of(&kids.iter().map(|k| k.secs).collect::<Vec<_>>());
        let hwm = kids.iter().map(|k| k.hwm_kb).max().unwrap_or(0);
        let sub = kids.iter().map(|k| k.subnormal).max().unwrap_or(0);
        let _ = writeln!(
            md,
            "| {len} s | {} | ±{:.1} % | {} | {:.1} MiB | {sub} |",
            format_time(s.median),
            s.iqr_pct() / 2.0,
            format_time(s.median / len),
            hwm as f64 / 1024.0
        );
        by_len.push((len, s.median, hwm, kids));
    }
    let per = |i: usize| by_len[i].1 / by_len[i].0;
    let linear = per(3) / per(0);
    let rss = by_len[3].2 as f64 / by_len[1].2 as f64;
    let segs = &by_len[3].3[0].segs;
    let seg_text: Vec<String> = segs.iter().map(|s| format_time(*s / 0.5)).collect();
    let _ =
        writeln!(
        md,
        "\nCost per simulated second, 8 s run / 0.5 s run: {linear:.3} (1 = linear). Per 0.5 s \
         segment of the 8 s run (per simulated second; pre-crash ABS braking, crash at 1.5 s, \
         then the car at rest): {}. Peak RSS, 8 s / 0.8 s: {rss:.3}. Subnormal values among the \
         streamed outputs: {} (the models flush them to zero).\n",
        seg_text.join(", "),
        by_len.iter().map(|b| b.3.iter().map(|k| k.subnormal).max().unwrap_or(0)).max().unwrap_or(0)
    );
    Ok((linear, rss))
}
