//! `--out` safety (issue 17): devices, FIFOs and symlinks are written through, directories
//! refused, interrupted runs leave no debris and never a partial file, JSON never carries
//! `null` for a number, empty results keep their header, every failure is one line with a
//! documented exit status.

use assert_cmd::Command;
use std::fs;
use std::path::Path;
use std::process::Stdio;
use std::time::Duration;

fn tirevib() -> Command {
    Command::cargo_bin("tirevib").unwrap()
}

fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

/// Run and expect failure with `code`; the message is one line and contains every needle.
fn fails(args: &[&str], code: i32, needles: &[&str]) -> String {
    let out = tirevib().args(args).output().unwrap();
    let e = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(out.status.code(), Some(code), "{args:?}: {e}");
    assert_eq!(e.trim_end().lines().count(), 1, "one line expected for {args:?}: {e}");
    assert!(e.starts_with("error: "), "{e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: {e} lacks {n}");
    }
    assert!(out.stdout.is_empty(), "{args:?} wrote to stdout");
    e
}

const RING_MODES: [&str; 4] = ["ring", "modes", "--n", "2..4"];

fn ring_modes_to(out: &Path) -> std::process::Output {
    tirevib().args(RING_MODES).arg("--out").arg(out).output().unwrap()
}

#[test]
fn a_device_node_is_written_through_not_replaced() {
    // Needs root (mknod); skipped otherwise. A copy of /dev/null in a temporary folder.
    if unsafe { libc::geteuid() } != 0 {
        eprintln!("skipped: mknod needs root");
        return;
    }
    let dir = tempfile::tempdir().unwrap();
    let null = dir.path().join("null");
    let c = std::ffi::CString::new(null.to_str().unwrap()).unwrap();
    let rc = unsafe { libc::mknod(c.as_ptr(), libc::S_IFCHR | 0o666, libc::makedev(1, 3)) };
    if rc != 0 {
        eprintln!("skipped: mknod failed (no CAP_MKNOD in this container?)");
        return;
    }
    let out = ring_modes_to(&null);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    use std::os::unix::fs::FileTypeExt;
    let m = fs::symlink_metadata(&null).unwrap();
    assert!(m.file_type().is_char_device(), "the device node was replaced: {m:?}");
    assert_eq!(names(dir.path()), vec!["null"], "a temporary was left behind");
}

#[test]
fn a_fifo_is_written_through() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe");
    let c = std::ffi::CString::new(fifo.to_str().unwrap()).unwrap();
    assert_eq!(unsafe { libc::mkfifo(c.as_ptr(), 0o600) }, 0);
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || fs::read_to_string(fifo).unwrap())
    };
    let out = ring_modes_to(&fifo);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = reader.join().unwrap();
    let direct = tirevib().args(RING_MODES).output().unwrap().stdout;
    assert_eq!(text.as_bytes(), &direct[..]);
    use std::os::unix::fs::FileTypeExt;
    assert!(fs::symlink_metadata(&fifo).unwrap().file_type().is_fifo());
    assert_eq!(names(dir.path()), vec!["pipe"]);
}

#[test]
fn a_symlink_is_followed_and_the_temporary_sits_next_to_its_target() {
    let dir = tempfile::tempdir().unwrap();
    fs::create_dir(dir.path().join("data")).unwrap();
    fs::write(dir.path().join("data/modes.txt"), "old").unwrap();
    let link = dir.path().join("link.txt");
    std::os::unix::fs::symlink("data/modes.txt", &link).unwrap();
    let out = ring_modes_to(&link);
    assert!(out.status.success());
    assert!(fs::symlink_metadata(&link).unwrap().file_type().is_symlink());
    let direct = tirevib().args(RING_MODES).output().unwrap().stdout;
    assert_eq!(fs::read(dir.path().join("data/modes.txt")).unwrap(), direct);
    assert_eq!(names(dir.path()), vec!["data", "link.txt"]);
    assert_eq!(names(&dir.path().join("data")), vec!["modes.txt"]);
}

#[test]
fn a_directory_is_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path().to_str().unwrap();
    let mut args = RING_MODES.to_vec();
    args.extend(["--out", d]);
    fails(&args, 4, &["is a directory"]);
    let slash = format!("{d}/new/");
    let mut args = RING_MODES.to_vec();
    args.extend(["--out", &slash]);
    fails(&args, 4, &["is a directory"]);
    assert!(names(dir.path()).is_empty());
}

/// A run long enough to be interrupted while computing (≈ 1 s, 4.9 MB of CSV).
const LONG_MAP: [&str; 8] = ["belt", "map", "--nmax", "48", "--fmax", "1000", "--df", "0.5"];

#[test]
fn an_interrupted_map_leaves_the_output_absent_or_whole_and_no_temporaries() {
    let dir = tempfile::tempdir().unwrap();
    let whole = dir.path().join("whole.csv");
    let st = tirevib().args(LONG_MAP).arg("--out").arg(&whole).output().unwrap();
    assert!(st.status.success());
    let reference = fs::read(&whole).unwrap();
    fs::remove_file(&whole).unwrap();
    let bin = assert_cmd::cargo::cargo_bin("tirevib");
    for (k, (signal, delay_ms)) in [
        (libc::SIGINT, 50),
        (libc::SIGTERM, 300),
        (libc::SIGINT, 700),
        (libc::SIGTERM, 2000),
    ]
    .into_iter()
    .enumerate()
    {
        let f = dir.path().join(format!("F{k}.csv"));
        let child = std::process::Command::new(&bin)
            .args(LONG_MAP)
            .arg("--out")
            .arg(&f)
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(delay_ms));
        unsafe { libc::kill(child.id() as i32, signal) };
        let out = child.wait_with_output().unwrap();
        match out.status.code() {
            Some(0) => assert_eq!(fs::read(&f).unwrap(), reference, "finished run is whole"),
            Some(c) => {
                assert_eq!(c, 128 + signal, "{}", String::from_utf8_lossy(&out.stderr));
                if f.exists() {
                    assert_eq!(fs::read(&f).unwrap(), reference, "F must be absent or whole");
                }
                let e = String::from_utf8_lossy(&out.stderr);
                assert!(e.contains("interrupted"), "{e}");
            }
            None => panic!("killed by the signal itself: the handler did not run"),
        }
        let left: Vec<String> = names(dir.path()).into_iter().filter(|n| n.starts_with('.')).collect();
        assert!(left.is_empty(), "temporaries left: {left:?}");
    }
}

#[test]
fn an_interrupted_report_leaves_no_partial_folder() {
    let dir = tempfile::tempdir().unwrap();
    let bin = assert_cmd::cargo::cargo_bin("tirevib");
    for delay_ms in [100, 250] {
        let out_dir = dir.path().join("rep");
        let mut child = std::process::Command::new(&bin)
            .args(["report", "--out"])
            .arg(&out_dir)
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .spawn()
            .unwrap();
        std::thread::sleep(Duration::from_millis(delay_ms));
        unsafe { libc::kill(child.id() as i32, libc::SIGINT) };
        let status = child.wait().unwrap();
        if out_dir.exists() {
            assert!(
                out_dir.join("index.html").exists(),
                "a report folder without index.html"
            );
        } else {
            assert_eq!(status.code(), Some(130));
        }
        let all = names(dir.path());
        assert!(all.iter().all(|n| n == "rep"), "debris: {all:?}");
        let _ = fs::remove_dir_all(&out_dir);
    }
}

#[test]
fn a_report_replaces_a_previous_report_but_never_a_folder_of_other_files() {
    let dir = tempfile::tempdir().unwrap();
    let rep = dir.path().join("rep");
    for _ in 0..2 {
        let out = tirevib()
            .args(["report", "--preset", "ring-wrangler", "--out"])
            .arg(&rep)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        assert!(rep.join("index.html").exists());
    }
    assert_eq!(names(dir.path()), vec!["rep"]);
    let home = dir.path().join("home");
    fs::create_dir(&home).unwrap();
    fs::write(home.join("thesis.tex"), "precious").unwrap();
    fails(
        &["report", "--preset", "ring-wrangler", "--out", home.to_str().unwrap()],
        1,
        &["is not a tirevib report"],
    );
    assert_eq!(names(&home), vec!["thesis.tex"]);
}

fn tyre(dir: &Path, name: &str, preset: &str, key: &str, value: &str) -> String {
    let text = String::from_utf8(tirevib().args(["presets", "--show", preset]).output().unwrap().stdout).unwrap();
    let mut done = false;
    let mut in_section = false;
    let text: String = text
        .lines()
        .map(|l| {
            in_section |= l.starts_with('[');
            if in_section && !done && l.starts_with(&format!("{key} = ")) {
                done = true;
                format!("{key} = {value}\n")
            } else {
                format!("{l}\n")
            }
        })
        .collect();
    assert!(done, "{preset} has no {key}");
    let p = dir.join(name);
    fs::write(&p, text).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn json_never_writes_null_for_a_number() {
    let dir = tempfile::tempdir().unwrap();
    // A tiny a0 puts the special point at Ω* ≈ 5e-155 rad/s where p1 overflows.
    let t = tyre(dir.path(), "a0.toml", "input-i", "a0", "-1e-308");
    for format in ["json", "csv", "table"] {
        let out = tirevib()
            .args(["rolling", "special-point", "--tire", &t, "--format", format])
            .output()
            .unwrap();
        let e = String::from_utf8_lossy(&out.stderr);
        assert!(
            !out.status.success(),
            "{format}: {}",
            String::from_utf8_lossy(&out.stdout)
        );
        assert!(!String::from_utf8_lossy(&out.stdout).contains("null"), "{format}");
        assert_eq!(e.trim_end().lines().count(), 1, "{e}");
    }
    let csv = dir.path().join("f.csv");
    fs::write(&csv, "n,f_hz\n2,1e308\n3,50\n4,80\n5,90\n").unwrap();
    let out = tirevib()
        .args(["rolling", "identify", "--format", "json", "--frequencies"])
        .arg(&csv)
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(out.stdout.is_empty());
    let e = String::from_utf8_lossy(&out.stderr);
    assert_eq!(e.trim_end().lines().count(), 1, "{e}");
}

#[test]
fn no_source_file_builds_json_with_serde_json_json_macro() {
    // serde_json::json! writes NaN as null; every result goes through tirevib::json_object!.
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut offenders = Vec::new();
    for krate in [
        "crates/tirevib/src",
        "crates/tirevib-cli/src",
        "crates/tirevib-report/src",
    ] {
        let mut stack = vec![root.join(krate)];
        while let Some(d) = stack.pop() {
            for e in fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else if p.extension().is_some_and(|x| x == "rs") {
                    let text = fs::read_to_string(&p).unwrap();
                    let code = text.split("#[cfg(test)]").next().unwrap();
                    for (i, l) in code.lines().enumerate() {
                        if l.contains("json!(") && !l.trim_start().starts_with("//") {
                            offenders.push(format!("{}:{}", p.display(), i + 1));
                        }
                    }
                }
            }
        }
    }
    assert!(offenders.is_empty(), "use tirevib::json_object! instead: {offenders:?}");
}

#[test]
fn an_empty_result_keeps_its_header_and_says_why() {
    for (format, header) in [
        ("csv", "n,instability_rad_s,standing_wave_rad_s,standing_wave_kmh,f0_hz"),
        (
            "table",
            "n  instability_rad_s  standing_wave_rad_s  standing_wave_kmh  f0_hz",
        ),
    ] {
        let out = tirevib()
            .args(["ring", "critical-speeds", "--n", "1", "--format", format])
            .output()
            .unwrap();
        assert!(out.status.success());
        let text = String::from_utf8(out.stdout).unwrap();
        assert_eq!(text.lines().next(), Some(header), "{text}");
        let e = String::from_utf8(out.stderr).unwrap();
        assert!(
            e.starts_with("note: no critical speeds: only wave numbers s >= 2"),
            "{e}"
        );
    }
    let out = tirevib()
        .args(["shell", "modes", "--n", "5", "--fmax", "1", "--format", "csv"])
        .output()
        .unwrap();
    assert!(out.status.success());
    assert!(String::from_utf8(out.stdout)
        .unwrap()
        .starts_with("n,m,parity,speed_rad_s"));
    assert!(String::from_utf8(out.stderr)
        .unwrap()
        .contains("no natural frequency below --fmax 1 Hz"));
}

#[test]
fn usage_errors_are_one_line_with_status_2_and_negative_values_parse() {
    fails(
        &["ring", "modes", "--nope"],
        2,
        &["unexpected argument '--nope'", "usage: tirevib ring modes"],
    );
    fails(&["ring"], 2, &["ring"]);
    fails(&["ring", "modes", "--model", "bogus"], 2, &["bogus"]);
    // A negative number after its option is a value, not an unknown option.
    fails(&["belt", "map", "--df", "-1"], 1, &["--df", "-1"]);
    fails(&["belt", "map", "--fmax", "-5"], 1, &["--fmax"]);
    fails(&["ring", "shape", "--n", "-3"], 2, &["-3", "--n"]);
    // s = 0 parses but is an input error (status 1), not a numerical failure (3).
    fails(&["ring", "shape", "--n", "0"], 1, &["s = 0", "allowed s >= 1"]);
    fails(&["ring", "modes", "--n", "-3"], 1, &["--n", "-3"]);
}

#[test]
fn numbers_are_compact_and_control_characters_escaped_in_messages() {
    let e = fails(&["ring", "modes", "--speeds", "1e308"], 1, &["--speeds = \"1e308\""]);
    assert!(e.len() < 200, "{e}");
    let e = fails(&["ring", "modes", "--preset", "bad\u{1b}[31mname"], 1, &["\\u{1b}[31m"]);
    assert!(!e.contains('\u{1b}'), "{e}");
}
