//! A real browser opens the report from disk: headless Chromium driven by chromedriver over
//! the W3C WebDriver protocol (plain HTTP on localhost; the browser gets no network). Checks
//! that every image loaded (naturalWidth > 0), that the console has no errors, and saves a
//! screenshot to `target/report-browser/screenshot.png`. A deliberately broken page in the same
//! session proves that the checks detect a missing image and its console error.
//!
//! Needs the Debian packages `chromium` and `chromium-driver` (`.ci/run` installs them). Set
//! `TIREVIB_SKIP_BROWSER=1` to skip explicitly; otherwise a missing browser is a failure.

use serde_json::{json, Value};
use std::io::{Read, Write};
use std::net::{TcpListener, TcpStream};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

fn find(names: &[&str]) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    for dir in std::env::split_paths(&path) {
        for n in names {
            let p = dir.join(n);
            if p.is_file() {
                return Some(p);
            }
        }
    }
    None
}

/// The chromedriver process, killed when dropped.
struct Driver {
    child: Child,
    port: u16,
}

impl Drop for Driver {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// One HTTP/1.1 request with a JSON body; returns the JSON response.
fn http(port: u16, method: &str, path: &str, body: Option<&Value>) -> Result<Value, String> {
    let mut s = TcpStream::connect(("127.0.0.1", port)).map_err(|e| e.to_string())?;
    s.set_read_timeout(Some(Duration::from_secs(90)))
        .map_err(|e| e.to_string())?;
    let body = body.map(|b| b.to_string()).unwrap_or_default();
    let req = format!(
        "{method} {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n{body}",
        body.len()
    );
    s.write_all(req.as_bytes()).map_err(|e| e.to_string())?;
    // chromedriver keeps the connection open: read the head, then Content-Length bytes.
    let mut raw = Vec::new();
    let mut buf = [0u8; 65536];
    let head_end = loop {
        if let Some(i) = raw.windows(4).position(|w| w == b"\r\n\r\n") {
            break i + 4;
        }
        let n = s.read(&mut buf).map_err(|e| e.to_string())?;
        if n == 0 {
            return Err("connection closed before the response head".into());
        }
        raw.extend_from_slice(&buf[..n]);
    };
    let head = String::from_utf8_lossy(&raw[..head_end]).to_ascii_lowercase();
    let length = head
        .lines()
        .find_map(|l| l.strip_prefix("content-length:").map(|v| v.trim().parse::<usize>()))
        .transpose()
        .map_err(|e| e.to_string())?;
    match length {
        Some(len) => {
            while raw.len() < head_end + len {
                let n = s.read(&mut buf).map_err(|e| e.to_string())?;
                if n == 0 {
                    return Err("connection closed inside the body".into());
                }
                raw.extend_from_slice(&buf[..n]);
            }
        }
        None => {
            s.read_to_end(&mut raw).map_err(|e| e.to_string())?;
        }
    }
    let payload = String::from_utf8_lossy(&raw[head_end..]).into_owned();
    let payload = if head.contains("transfer-encoding: chunked") {
        dechunk(&payload)
    } else {
        payload
    };
    serde_json::from_str(&payload).map_err(|e| format!("{e}: {payload}"))
}

fn dechunk(mut s: &str) -> String {
    let mut out = String::new();
    while let Some((size, rest)) = s.split_once("\r\n") {
        let n = usize::from_str_radix(size.trim(), 16).unwrap_or(0);
        if n == 0 || rest.len() < n {
            break;
        }
        out.push_str(&rest[..n]);
        s = rest[n..].trim_start_matches("\r\n");
    }
    out
}

fn base64_decode(s: &str) -> Vec<u8> {
    let val = |c: u8| match c {
        b'A'..=b'Z' => Some(c - b'A'),
        b'a'..=b'z' => Some(c - b'a' + 26),
        b'0'..=b'9' => Some(c - b'0' + 52),
        b'+' => Some(62),
        b'/' => Some(63),
        _ => None,
    };
    let digits: Vec<u8> = s.bytes().filter_map(val).collect();
    let mut out = Vec::with_capacity(digits.len() * 3 / 4);
    for c in digits.chunks(4) {
        let n = c
            .iter()
            .enumerate()
            .fold(0u32, |a, (i, &d)| a | (u32::from(d) << (18 - 6 * i)));
        out.push((n >> 16) as u8);
        if c.len() > 2 {
            out.push((n >> 8) as u8);
        }
        if c.len() > 3 {
            out.push(n as u8);
        }
    }
    out
}

fn start_driver(driver: &Path) -> Driver {
    let port = TcpListener::bind("127.0.0.1:0").unwrap().local_addr().unwrap().port();
    let child = Command::new(driver)
        .arg(format!("--port={port}"))
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("cannot start chromedriver");
    let d = Driver { child, port };
    let t0 = Instant::now();
    loop {
        if let Ok(v) = http(port, "GET", "/status", None) {
            if v["value"]["ready"] == true {
                return d;
            }
        }
        assert!(
            t0.elapsed() < Duration::from_secs(20),
            "chromedriver did not become ready"
        );
        std::thread::sleep(Duration::from_millis(100));
    }
}

/// What the browser saw on one page.
struct PageState {
    /// (src, complete, naturalWidth)
    images: Vec<(String, bool, u64)>,
    /// SEVERE console entries.
    errors: Vec<String>,
}

fn visit(port: u16, session: &str, file: &Path) -> PageState {
    let url = format!("file://{}", file.display());
    let v = http(
        port,
        "POST",
        &format!("/session/{session}/url"),
        Some(&json!({ "url": url })),
    )
    .unwrap();
    assert!(v["value"].is_null(), "navigation failed: {v}");
    // Wait until the document is parsed and every image has finished (loaded or failed): under
    // load the first answers can come before the parser has reached the last images.
    let script = "return document.readyState !== 'complete' ? null : Array.from(document.images).map(i => [i.getAttribute('src'), i.complete, i.naturalWidth]);";
    let t0 = Instant::now();
    let images = loop {
        let v = http(
            port,
            "POST",
            &format!("/session/{session}/execute/sync"),
            Some(&json!({ "script": script, "args": [] })),
        )
        .unwrap();
        if v["value"].is_null() && t0.elapsed() <= Duration::from_secs(20) {
            std::thread::sleep(Duration::from_millis(100));
            continue;
        }
        let imgs: Vec<(String, bool, u64)> = v["value"]
            .as_array()
            .unwrap_or_else(|| panic!("script failed or the page never finished loading: {v}"))
            .iter()
            .map(|i| {
                (
                    i[0].as_str().unwrap_or("").to_string(),
                    i[1].as_bool().unwrap_or(false),
                    i[2].as_u64().unwrap_or(0),
                )
            })
            .collect();
        if imgs.iter().all(|i| i.1) || t0.elapsed() > Duration::from_secs(20) {
            break imgs;
        }
        std::thread::sleep(Duration::from_millis(100));
    };
    let mut log = http(
        port,
        "POST",
        &format!("/session/{session}/se/log"),
        Some(&json!({ "type": "browser" })),
    )
    .unwrap();
    if !log["value"].is_array() {
        log = http(
            port,
            "POST",
            &format!("/session/{session}/log"),
            Some(&json!({ "type": "browser" })),
        )
        .unwrap();
    }
    let entries = log["value"]
        .as_array()
        .unwrap_or_else(|| panic!("no browser log: {log}"));
    let errors = entries
        .iter()
        .filter(|e| e["level"] == "SEVERE")
        .map(|e| e["message"].as_str().unwrap_or("").to_string())
        .collect();
    PageState { images, errors }
}

#[test]
fn chromium_loads_every_image_without_console_errors() {
    if std::env::var_os("TIREVIB_SKIP_BROWSER").is_some() {
        eprintln!("SKIPPED browser test: TIREVIB_SKIP_BROWSER is set");
        return;
    }
    let chromium = find(&["chromium", "chromium-browser", "google-chrome"]).expect(
        "chromium not found: apt-get install -y chromium chromium-driver (.ci/run does), or set TIREVIB_SKIP_BROWSER=1",
    );
    let driver_bin = find(&["chromedriver"]).expect("chromedriver not found: apt-get install -y chromium-driver");

    let work = Path::new(env!("CARGO_TARGET_TMPDIR")).join("report-browser");
    let _ = std::fs::remove_dir_all(&work);
    let rep = work.join("report");
    let out = assert_cmd::Command::cargo_bin("tirevib")
        .unwrap()
        .arg("report")
        .arg("--out")
        .arg(&rep)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    // The negative control: a page with a missing image.
    let broken = rep.join("broken-control.html");
    std::fs::write(
        &broken,
        "<!DOCTYPE html><html><body><img src=\"does-not-exist.png\"></body></html>",
    )
    .unwrap();

    let d = start_driver(&driver_bin);
    let profile = tempfile::tempdir().unwrap();
    let caps = json!({ "capabilities": { "alwaysMatch": {
        "browserName": "chrome",
        "goog:loggingPrefs": { "browser": "ALL" },
        "goog:chromeOptions": {
            "binary": chromium.to_string_lossy(),
            "args": ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
                     "--disable-component-update", "--disable-sync", "--no-first-run",
                     "--disable-dev-shm-usage", "--hide-scrollbars", "--window-size=1280,1800",
                     format!("--user-data-dir={}", profile.path().display())]
        }
    }}});
    let s = http(d.port, "POST", "/session", Some(&caps)).unwrap();
    let session = s["value"]["sessionId"]
        .as_str()
        .unwrap_or_else(|| panic!("no WebDriver session: {s}"))
        .to_string();

    let control = visit(d.port, &session, &broken);
    let page = visit(d.port, &session, &rep.join("index.html"));
    let shot = http(d.port, "GET", &format!("/session/{session}/screenshot"), None).unwrap();
    // A second view, scrolled to the first figure (the README's screenshot comes from it).
    let _ = http(
        d.port,
        "POST",
        &format!("/session/{session}/execute/sync"),
        Some(&json!({ "script": "document.querySelector('figure').scrollIntoView(); return 0;", "args": [] })),
    )
    .unwrap();
    let shot_fig = http(d.port, "GET", &format!("/session/{session}/screenshot"), None).unwrap();
    let _ = http(d.port, "DELETE", &format!("/session/{session}"), None);
    drop(d);

    // The checks can fail: the broken control page is caught by both.
    assert_eq!(control.images.len(), 1);
    assert_eq!(control.images[0].2, 0, "missing image must have naturalWidth 0");
    assert!(!control.errors.is_empty(), "missing image must log a console error");

    let html = std::fs::read_to_string(rep.join("index.html")).unwrap();
    assert_eq!(page.images.len(), html.matches("<img ").count());
    assert!(page.images.len() >= 5);
    for (src, complete, w) in &page.images {
        assert!(*complete && *w > 0, "image {src} did not load (naturalWidth {w})");
    }
    assert!(page.errors.is_empty(), "console errors: {:?}", page.errors);

    let png = base64_decode(shot["value"].as_str().expect("screenshot"));
    assert_eq!(&png[1..4], b"PNG");
    std::fs::write(work.join("screenshot.png"), &png).unwrap();
    let png = base64_decode(shot_fig["value"].as_str().expect("screenshot"));
    assert_eq!(&png[1..4], b"PNG");
    std::fs::write(work.join("screenshot-figures.png"), &png).unwrap();
    eprintln!("screenshot: {}", work.join("screenshot.png").display());
}
