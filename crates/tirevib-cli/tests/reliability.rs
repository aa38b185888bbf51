//! Every input ends quickly in a result or a clear error (issues 13 and 17). Each reproducer of
//! a former hang, abort or memory blow-up runs under a watchdog (the process is killed and the
//! test fails if it has not ended after a generous limit: a hang detector, not a timing
//! assertion) and under an address-space limit (setrlimit), so a regression fails instead of
//! exhausting the machine.

use std::os::unix::process::CommandExt;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

/// Watchdog: a run still going after this is a hang.
const WATCHDOG: Duration = Duration::from_secs(60);
/// Address-space limit of each run (the normal commands need well under 200 MB).
const MEMORY_LIMIT: u64 = 2 << 30;

fn run_limited(args: &[&str]) -> Output {
    let bin = assert_cmd::cargo::cargo_bin("tirevib");
    let mut cmd = Command::new(bin);
    cmd.args(args).stdout(Stdio::piped()).stderr(Stdio::piped());
    unsafe {
        cmd.pre_exec(|| {
            let lim = libc::rlimit {
                rlim_cur: MEMORY_LIMIT,
                rlim_max: MEMORY_LIMIT,
            };
            if libc::setrlimit(libc::RLIMIT_AS, &lim) != 0 {
                return Err(std::io::Error::last_os_error());
            }
            Ok(())
        });
    }
    let mut child = cmd.spawn().unwrap();
    let start = Instant::now();
    // Drain the pipes on threads so a large output cannot block the child.
    let mut so = child.stdout.take().unwrap();
    let mut se = child.stderr.take().unwrap();
    let t_out = std::thread::spawn(move || {
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut so, &mut v).unwrap();
        v
    });
    let t_err = std::thread::spawn(move || {
        let mut v = Vec::new();
        std::io::Read::read_to_end(&mut se, &mut v).unwrap();
        v
    });
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if start.elapsed() > WATCHDOG {
            let _ = child.kill();
            let _ = child.wait();
            panic!("hang: {args:?} still running after {WATCHDOG:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    Output {
        status,
        stdout: t_out.join().unwrap(),
        stderr: t_err.join().unwrap(),
    }
}

/// The run ended by itself with 0 (result) or a documented error status and one error line.
fn ends_cleanly(args: &[&str]) -> (i32, String) {
    let out = run_limited(args);
    let e = String::from_utf8_lossy(&out.stderr).into_owned();
    let code = out
        .status
        .code()
        .unwrap_or_else(|| panic!("{args:?} died by a signal (abort or out of memory): {e}"));
    assert!([0, 1, 3].contains(&code), "{args:?}: status {code}: {e}");
    if code != 0 {
        let errors: Vec<&str> = e.lines().filter(|l| l.starts_with("error: ")).collect();
        assert_eq!(errors.len(), 1, "{args:?}: {e}");
        assert_eq!(e.trim_end().lines().count(), 1, "only the error line on failure: {e}");
        assert!(out.stdout.is_empty());
    } else {
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(
            !text.contains("NaN") && !text.contains("null") && !text.contains("inf"),
            "{args:?}"
        );
    }
    (code, e)
}

fn tyre(dir: &Path, preset: &str, changes: &[(&str, &str)]) -> String {
    let out = Command::new(assert_cmd::cargo::cargo_bin("tirevib"))
        .args(["presets", "--show", preset])
        .output()
        .unwrap();
    let mut t: toml::Table = toml::from_str(&String::from_utf8(out.stdout).unwrap()).unwrap();
    let name = format!(
        "{preset}-{}.toml",
        changes.iter().map(|(k, v)| format!("{k}{v}")).collect::<String>()
    );
    for (k, v) in changes {
        let (sec, key) = k.split_once('.').unwrap();
        let tab = t.get_mut(sec).unwrap().as_table_mut().unwrap();
        tab.insert(key.to_string(), toml::Value::Float(v.parse().unwrap()));
    }
    let p = dir.join(name.replace('/', "_"));
    std::fs::write(&p, toml::to_string(&t).unwrap()).unwrap();
    p.to_str().unwrap().to_string()
}

#[test]
fn former_hangs_of_the_root_finder_end() {
    let dir = tempfile::tempdir().unwrap();
    for (cmd, preset, changes) in [
        ("ring", "ring-wrangler", vec![("ring.pressure", "1.04e123")]),
        ("ring", "ring-wrangler", vec![("ring.pressure", "1e78")]),
        ("ring", "ring-wrangler", vec![("ring.thickness", "1e-100")]),
        (
            "rolling",
            "input-i",
            vec![("rolling.a1", "4.0e127"), ("rolling.a2", "5e-324")],
        ),
        ("rolling", "input-i", vec![("rolling.a1", "1e308")]),
        ("rolling", "input-i", vec![("rolling.a1", "-1e308")]),
        ("shell", "shell-example", vec![("shell.foundation_radial", "1e308")]),
    ] {
        let t = tyre(dir.path(), preset, &changes);
        let (code, e) = ends_cleanly(&[cmd, "modes", "--tire", &t]);
        // Now rejected by the physical bounds, naming the field.
        assert_eq!(code, 1, "{changes:?}: {e}");
        assert!(e.contains(changes[0].0) || e.contains(changes.last().unwrap().0), "{e}");
    }
}

#[test]
fn former_aborts_and_memory_blow_ups_end_in_clear_errors() {
    let dir = tempfile::tempdir().unwrap();
    for (changes, needle) in [
        (vec![("shell.radius", "1e7")], "shell.radius = 1e7"),
        (vec![("shell.youngs_modulus", "1e-9")], "shell.youngs_modulus = 1e-9"),
        (
            vec![("shell.youngs_modulus", "5e-324")],
            "shell.youngs_modulus = 5e-324",
        ),
        (vec![("shell.length", "1e-308")], "shell.length = 1e-308"),
    ] {
        let t = tyre(dir.path(), "shell-example", &changes);
        let (code, e) = ends_cleanly(&["shell", "modes", "--tire", &t]);
        assert_eq!(code, 1, "{e}");
        assert!(e.contains(needle), "{e}");
        assert!(!e.contains("axial_tension"), "blamed a field the user never set: {e}");
    }
    // Within the physical bounds but with a scan far too large: refused before allocating.
    let t = tyre(
        dir.path(),
        "shell-example",
        &[("shell.youngs_modulus", "1e3"), ("shell.radius", "100")],
    );
    let (code, e) = ends_cleanly(&["shell", "modes", "--tire", &t, "--max-work", "1e30"]);
    assert_eq!(code, 1, "{e}");
    assert!(e.contains("scan points per wave number"), "{e}");
}

#[test]
fn requests_beyond_the_work_limit_are_refused_before_starting() {
    for (args, narrow) in [
        (
            vec![
                "shell",
                "shape",
                "--field",
                "--points",
                "10000",
                "--phi-points",
                "10000",
            ],
            "--points",
        ),
        (
            vec!["shell", "campbell", "--speed-range", "0:200:100000"],
            "--speed-range",
        ),
        (vec!["belt", "map", "--nmax", "2000", "--fmax", "1e6"], "--nmax"),
        (
            vec!["belt", "mobility", "--nmax", "2000", "--fmax", "1e5", "--df", "0.1"],
            "--nmax",
        ),
        (
            vec![
                "ring",
                "modes",
                "--n",
                "1..10000",
                "--speeds",
                "0,1,2,3,4,5,6,7,8,9,10,11,12,13,14,15,16,17",
            ],
            "--n",
        ),
        (
            vec!["rolling", "campbell", "--speed-range", "0:200:100000", "--fmax", "5000"],
            "--speed-range",
        ),
    ] {
        let (code, e) = ends_cleanly(&args);
        assert_eq!(code, 1, "{args:?}: {e}");
        assert!(
            e.contains("work units") && e.contains("the limit is 1e7") && e.contains("--max-work"),
            "{e}"
        );
        assert!(e.contains(narrow), "{e}");
    }
    // --max-work raises the limit (a cheap request that the default would refuse).
    let args = ["belt", "map", "--nmax", "100", "--fmax", "10000", "--df", "10"];
    assert_eq!(ends_cleanly(&args).0, 0);
    let (code, e) = ends_cleanly(&[
        "belt",
        "map",
        "--nmax",
        "100",
        "--fmax",
        "10000",
        "--df",
        "10",
        "--max-work",
        "1e5",
    ]);
    assert_eq!(code, 1, "{e}");
    let (code, e) = ends_cleanly(&["ring", "modes", "--max-work", "-1"]);
    assert_eq!(code, 1, "{e}");
    assert!(e.contains("--max-work"), "{e}");
}

#[test]
fn output_is_identical_whatever_the_number_of_threads() {
    let bin = assert_cmd::cargo::cargo_bin("tirevib");
    for args in [
        vec![
            "shell",
            "campbell",
            "--n",
            "1..6",
            "--speed-range",
            "0:200:9",
            "--format",
            "csv",
        ],
        vec!["shell", "modes", "--speeds", "0,150", "--format", "json"],
        vec![
            "belt", "map", "--nmax", "12", "--fmax", "300", "--speed", "20", "--format", "csv",
        ],
        vec!["belt", "mobility", "--fmax", "300", "--format", "json"],
        vec!["rolling", "campbell", "--speed-range", "0:200:21", "--format", "csv"],
        vec!["ring", "modes", "--speeds", "0,50,100,150", "--format", "json"],
    ] {
        let mut outs = Vec::new();
        for threads in ["1", "2", "3"] {
            let o = Command::new(&bin)
                .args(&args)
                .env("RAYON_NUM_THREADS", threads)
                .output()
                .unwrap();
            assert!(o.status.success(), "{args:?}");
            outs.push(o.stdout);
        }
        assert_eq!(outs[0], outs[1], "{args:?}: 1 vs 2 threads");
        assert_eq!(outs[0], outs[2], "{args:?}: 1 vs 3 threads");
    }
}

/// The report's files are the same bytes with 1 and 2 threads (its sections run in parallel),
/// `warnings.json` included (a tyre with warnings: the rolling contact angle 1e-3 short of 2π);
/// index.html differs only in the run time of its footer, the UFF files in their creation time.
#[test]
fn the_report_is_identical_whatever_the_number_of_threads() {
    let bin = assert_cmd::cargo::cargo_bin("tirevib");
    let dir = tempfile::tempdir().unwrap();
    let near = tyre(dir.path(), "input-i", &[("rolling.contact_angle", "6.282185307179586")]);
    let read = |root: &Path| -> Vec<(String, Vec<u8>)> {
        let mut files = Vec::new();
        let mut stack = vec![root.to_path_buf()];
        while let Some(d) = stack.pop() {
            for e in std::fs::read_dir(&d).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else {
                    let name = p.strip_prefix(root).unwrap().to_string_lossy().into_owned();
                    let mut bytes = std::fs::read(&p).unwrap();
                    if name == "index.html" {
                        let text = String::from_utf8(bytes).unwrap();
                        let (a, rest) = text.split_once("Generated by tirevib").unwrap();
                        let (_, b) = rest.split_once("Every figure").unwrap();
                        bytes = format!("{a}{b}").into_bytes();
                    } else if name.ends_with(".uff") {
                        // Without the creation time of the headers (`24-DEC-26 03:16:42`).
                        let text = String::from_utf8(bytes).unwrap();
                        let is_date = |l: &str| {
                            let l = l.trim_end().as_bytes();
                            l.len() == 18 && l[2] == b'-' && l[6] == b'-' && l[12] == b':'
                        };
                        bytes = text
                            .lines()
                            .filter(|l| !is_date(l))
                            .collect::<Vec<_>>()
                            .join("\n")
                            .into_bytes();
                    }
                    files.push((name, bytes));
                }
            }
        }
        files.sort();
        files
    };
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let out = dir.path().join(format!("report-{threads}"));
        let o = Command::new(&bin)
            .args([
                "report",
                "--preset",
                "ring-wrangler",
                "--preset",
                "wrangler-fig13",
                "--preset",
                "input-i",
            ])
            .args(["--tire", &near, "--out"])
            .arg(&out)
            .env("RAYON_NUM_THREADS", threads)
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        outs.push((read(&out), o.stderr));
    }
    let names = |f: &[(String, Vec<u8>)]| f.iter().map(|(n, _)| n.clone()).collect::<Vec<_>>();
    assert_eq!(names(&outs[0].0), names(&outs[1].0));
    for ((name, a), (_, b)) in outs[0].0.iter().zip(&outs[1].0) {
        assert!(a == b, "{name} differs between 1 and 2 threads");
    }
    let warnings = |e: &[u8]| -> Vec<String> {
        String::from_utf8_lossy(e)
            .lines()
            .filter(|l| l.starts_with("warning: "))
            .map(String::from)
            .collect()
    };
    assert!(!warnings(&outs[0].1).is_empty());
    assert_eq!(warnings(&outs[0].1), warnings(&outs[1].1));
}

/// Issue 17: the belt model stopped with "matrix of size 8 is singular" at n = 0 below
/// ≈ 0.34 Hz (every f ≤ 0.21 Hz), in map, mobility and peaks, both sidewall forms. Every f > 0
/// is now solved (the accuracy against the transfer-matrix formulation is a library test).
#[test]
fn the_belt_works_at_every_frequency_down_to_the_static_limit() {
    let dir = tempfile::tempdir().unwrap();
    let consistent = {
        let out = Command::new(assert_cmd::cargo::cargo_bin("tirevib"))
            .args(["presets", "--show", "wrangler-fig13"])
            .output()
            .unwrap();
        let text = String::from_utf8(out.stdout)
            .unwrap()
            .replace("form = \"paper\"", "form = \"consistent\"");
        assert!(text.contains("\"consistent\""));
        let p = dir.path().join("consistent.toml");
        std::fs::write(&p, text).unwrap();
        p.to_str().unwrap().to_string()
    };
    for tire in [None, Some(consistent.as_str())] {
        let with = |args: &[&str]| -> Vec<String> {
            let mut v: Vec<String> = args.iter().map(|s| s.to_string()).collect();
            if let Some(t) = tire {
                v.extend(["--tire".to_string(), t.to_string()]);
            }
            v
        };
        for args in [
            with(&["belt", "map", "--df", "0.2", "--fmax", "10", "--format", "csv"]),
            with(&[
                "belt", "map", "--df", "0.01", "--fmax", "0.5", "--nmax", "2", "--speed", "30",
            ]),
            with(&["belt", "map", "--df", "1e-6", "--fmax", "1e-6", "--nmax", "0"]),
            with(&["belt", "mobility", "--df", "0.01", "--fmax", "1", "--nmax", "4"]),
            with(&[
                "belt",
                "peaks",
                "--n",
                "0",
                "--df",
                "0.05",
                "--fmax",
                "60",
                "--force",
                "circumferential",
            ]),
        ] {
            let a: Vec<&str> = args.iter().map(|s| s.as_str()).collect();
            let (code, e) = ends_cleanly(&a);
            assert_eq!(code, 0, "{a:?}: {e}");
        }
    }
    // A force exactly at the left edge acts on the belt (the modal solution lost it: the
    // response was ~1e-20 instead of ~1e-6 m/s/N).
    let out = run_limited(&[
        "belt",
        "map",
        "--nmax",
        "0",
        "--fmax",
        "2",
        "--force",
        "radial",
        "--response",
        "axial",
        "--force-at",
        "-0.1005",
        "--response-at",
        "0.1005",
        "--format",
        "csv",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    for line in text.lines().skip(1) {
        let abs: f64 = line.rsplit(',').next().unwrap().parse().unwrap();
        assert!(abs > 1e-8, "edge load lost: {line}");
    }
}
