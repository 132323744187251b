//! Tests of the result folder.
use super::*;

#[test]
fn utc_now_has_the_iso_shape() {
    let s = utc_now();
    assert_eq!(s.len(), 20, "{s}");
    assert!(s.starts_with("20") && s.ends_with('Z'), "{s}");
}

#[test]
fn a_commit_replaces_the_folder_whole_and_a_drop_leaves_it() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("results");
    std::fs::create_dir(&out).unwrap();
    std::fs::write(out.join("summary.json"), "old").unwrap();
    std::fs::write(out.join("a.csv"), "old").unwrap();
    // Dropped without a commit: the old set stays, nothing is left beside it.
    {
        let r = ResultDir::begin(&out).unwrap();
        std::fs::write(r.result().join("summary.json"), "new").unwrap();
    }
    assert_eq!(
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
        "old"
    );
    let names = |p: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(p)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(d.path()), ["results"]);
    let r = ResultDir::begin(&out).unwrap();
    std::fs::write(r.result().join("summary.json"), "new").unwrap();
    r.commit().unwrap();
    assert_eq!(names(&out), ["summary.json"]);
    assert_eq!(
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
        "new"
    );
    assert_eq!(names(d.path()), ["results"]);
}

#[test]
fn a_second_run_is_refused_naming_the_first() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("results");
    let first = ResultDir::begin(&out).unwrap();
    let e = ResultDir::begin(&out)
        .err()
        .expect("the second run was let in");
    assert!(
        e.0.contains("another study is writing there")
            && e.0.contains(&format!("pid {}", std::process::id()))
            && e.0.contains("started 20"),
        "{e}"
    );
    drop(first);
    ResultDir::begin(&out).unwrap();
}

#[test]
fn a_folder_with_other_folders_or_a_symlink_is_refused() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("home");
    std::fs::create_dir_all(out.join("projects")).unwrap();
    let e = ResultDir::begin(&out).err().unwrap();
    assert!(
        e.0.contains("projects/") && e.0.contains("does not write"),
        "{e}"
    );
    let link = d.path().join("link");
    std::os::unix::fs::symlink(&out, &link).unwrap();
    let e = ResultDir::begin(&link).err().unwrap();
    assert!(e.0.contains("symbolic link"), "{e}");
    for bad in [".", "/"] {
        let e = ResultDir::begin(Path::new(bad)).err().unwrap();
        assert!(e.0.contains("give the name of a folder"), "{e}");
    }
}

#[test]
fn loose_files_are_kept_and_the_studys_own_replaced() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("results");
    std::fs::create_dir_all(out.join("figures")).unwrap();
    std::fs::write(out.join("bench.md"), "bench").unwrap();
    std::fs::write(out.join("old.csv"), "old").unwrap();
    std::fs::write(out.join("figures/fig07.png"), "old").unwrap();
    std::os::unix::fs::symlink("/nowhere", out.join("notes")).unwrap();
    let r = ResultDir::begin(&out).unwrap();
    std::fs::write(r.result().join("new.csv"), "new").unwrap();
    r.commit().unwrap();
    let mut names: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names, ["bench.md", "new.csv", "notes"]);
    assert_eq!(
        std::fs::read_to_string(out.join("bench.md")).unwrap(),
        "bench"
    );
    assert_eq!(
        std::fs::read_link(out.join("notes")).unwrap(),
        Path::new("/nowhere")
    );
}

#[test]
fn leftovers_of_a_killed_run_are_removed_and_an_old_set_put_back() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("results");
    // A run killed between the two renames of the fallback: the old set in <staging>/old.
    let left = d.path().join(".results.crashsim-999999");
    std::fs::create_dir_all(left.join("old")).unwrap();
    std::fs::write(left.join("old/summary.json"), "old").unwrap();
    std::fs::create_dir_all(left.join("work/tmp")).unwrap();
    let r = ResultDir::begin(&out).unwrap();
    assert!(!left.exists());
    assert_eq!(
        std::fs::read_to_string(out.join("summary.json")).unwrap(),
        "old"
    );
    drop(r);
}

#[test]
fn an_abandoned_run_keeps_its_journal_for_the_next_one_only() {
    let d = tempfile::tempdir().unwrap();
    let out = d.path().join("sweep");
    let (r, salvaged) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
    assert!(salvaged.is_empty());
    std::fs::write(r.staging().join("journal.jsonl"), "row 1\n").unwrap();
    std::fs::write(r.result().join("sweep.csv"), "partial").unwrap();
    let staging = r.staging().to_path_buf();
    r.abandon_keeping("journal.jsonl");
    // The staging folder holds the journal only; the lock is free; no `out`.
    let names: Vec<_> = std::fs::read_dir(&staging)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["journal.jsonl"]);
    assert!(!out.exists());
    let (r, salvaged) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
    assert_eq!(salvaged, [b"row 1\n".to_vec()]);
    assert!(!staging.exists() || staging == r.staging());
    r.commit().unwrap();
    // A plain begin removes such leftovers without reading them.
    let (r, _) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
    std::fs::write(r.staging().join("journal.jsonl"), "row 2\n").unwrap();
    r.abandon_keeping("journal.jsonl");
    drop(ResultDir::begin(&out).unwrap());
    let (_r, salvaged) = ResultDir::begin_keeping(&out, "journal.jsonl").unwrap();
    assert!(salvaged.is_empty());
}
