//! The lessons as golden tests: every `lessons/NN-*.m` runs through
//! `odelab run` and its transcript (standard output, then standard error)
//! must equal `tests/golden/NN-*.txt`; every figure it draws must exist as
//! a valid SVG and PNG of a sensible size; the whole directory must run
//! with every cross-check passing.
//!
//! Regenerate the transcripts with `ODELAB_BLESS=1 cargo test --release
//! --test lessons`, then read the diff before committing: a golden file is
//! only as right as the person who read it. The numbers the lessons print
//! are checked inside the lessons themselves (`assert` against values
//! derived by hand or a second method), so a transcript records them; it
//! does not vouch for them.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn lessons() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(root().join("lessons"))
        .expect("lessons/ exists")
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "m"))
        .collect();
    files.sort();
    files
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("odelab-lessons-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

/// Run `odelab run PATH --out OUT`: (exit code, stdout, stderr).
fn run(path: &Path, out: &Path) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_odelab"))
        .arg("run")
        .arg(path)
        .arg("--out")
        .arg(out)
        .current_dir(root())
        .output()
        .expect("odelab runs");
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into_owned(),
        String::from_utf8_lossy(&o.stderr).into_owned(),
    )
}

/// The transcript: stdout, then stderr without the line naming the
/// (temporary) figure folder.
fn transcript(stdout: &str, stderr: &str) -> String {
    let err: String = stderr
        .lines()
        .filter(|l| !l.contains("figure files in"))
        .map(|l| format!("{l}\n"))
        .collect();
    format!("{stdout}--- stderr ---\n{err}")
}

/// Width and height from a PNG's IHDR chunk, if it is a PNG.
fn png_size(bytes: &[u8]) -> Option<(u32, u32)> {
    const SIGNATURE: &[u8] = &[0x89, b'P', b'N', b'G', 0x0d, 0x0a, 0x1a, 0x0a];
    if bytes.len() < 24 || &bytes[..8] != SIGNATURE || &bytes[12..16] != b"IHDR" {
        return None;
    }
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    Some((be(&bytes[16..20]), be(&bytes[20..24])))
}

fn check_figures(stem: &str, out: &Path) -> usize {
    let mut n = 0;
    for k in 1.. {
        let svg = out.join(format!("{stem}-fig{k}.svg"));
        let png = out.join(format!("{stem}-fig{k}.png"));
        if !svg.exists() && !png.exists() {
            break;
        }
        let text =
            std::fs::read_to_string(&svg).unwrap_or_else(|_| panic!("{} is text", svg.display()));
        assert!(
            text.trim_start().starts_with("<svg") && text.trim_end().ends_with("</svg>"),
            "{} is not an SVG document",
            svg.display()
        );
        assert!(text.len() > 2_000, "{} is nearly empty", svg.display());
        assert!(
            text.matches("<text").count() >= 4,
            "{} has no tick labels",
            svg.display()
        );
        let bytes = std::fs::read(&png).unwrap_or_else(|_| panic!("{} exists", png.display()));
        let (w, h) = png_size(&bytes).unwrap_or_else(|| panic!("{} is not a PNG", png.display()));
        assert!(
            (640..=2000).contains(&w) && (480..=2000).contains(&h),
            "{}: {w}×{h}",
            png.display()
        );
        assert!(bytes.len() > 10_000, "{} is nearly empty", png.display());
        n += 1;
    }
    n
}

#[test]
fn every_lesson_matches_its_golden_transcript_and_draws_its_figures() {
    let bless = std::env::var_os("ODELAB_BLESS").is_some();
    let golden_dir = root().join("tests/golden");
    let mut problems = Vec::new();
    let all = lessons();
    assert!(
        all.len() >= 9,
        "the course has nine lessons, found {}",
        all.len()
    );
    for lesson in &all {
        let stem = lesson
            .file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("lesson")
            .to_string();
        let out = scratch(&stem);
        let (code, stdout, stderr) = run(lesson, &out);
        assert_eq!(code, 0, "{stem} failed:\n{stderr}");
        let got = transcript(&stdout, &stderr);
        let golden = golden_dir.join(format!("{stem}.txt"));
        if bless {
            std::fs::create_dir_all(&golden_dir).expect("golden dir");
            std::fs::write(&golden, &got).expect("write golden");
        } else {
            match std::fs::read_to_string(&golden) {
                Ok(want) if want == got => {}
                Ok(want) => {
                    let line = want
                        .lines()
                        .zip(got.lines())
                        .position(|(a, b)| a != b)
                        .unwrap_or(want.lines().count().min(got.lines().count()));
                    problems.push(format!(
                        "{stem}: transcript differs from {} at line {}:\n  want: {:?}\n  got:  {:?}",
                        golden.display(),
                        line + 1,
                        want.lines().nth(line).unwrap_or(""),
                        got.lines().nth(line).unwrap_or("")
                    ));
                }
                Err(_) => problems.push(format!("{stem}: no golden file {}", golden.display())),
            }
        }
        let figures = check_figures(&stem, &out);
        assert!(figures >= 1, "{stem} drew no figure");
        let _ = std::fs::remove_dir_all(&out);
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_whole_course_runs_and_every_crosscheck_passes() {
    let out = scratch("all");
    let (code, stdout, stderr) = run(&root().join("lessons"), &out);
    assert_eq!(code, 0, "{stderr}");
    assert!(stdout.contains("Cross-checks:"), "no cross-check table");
    let summary = stdout
        .lines()
        .rev()
        .find(|l| l.contains(" passed, "))
        .expect("a summary line");
    assert!(summary.contains(" 0 failed"), "{summary}");
    let passed: usize = summary
        .split_whitespace()
        .next()
        .and_then(|n| n.parse().ok())
        .expect("a count");
    // Lessons 01-06 solve at least twelve IVPs in closed form.
    assert!(passed >= 12, "{summary}");
    assert!(stdout.lines().filter(|l| l.ends_with("pass")).count() == passed);
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn a_wrong_closed_form_fails_its_crosscheck_and_the_run() {
    // The seed's "solution" of x'' - 4x' + 16x = 0 is not one; the
    // cross-check must see it, and `crosscheck` reports it.
    let dir = scratch("wrong");
    let script = dir.join("wrong.m");
    std::fs::write(
        &script,
        "r = crosscheck('3/2*sin(4*t) - 1/4*cos(4*t) + 1/4', 'D2x - 4*Dx + 16*x = 0');\n\
         assert(~r.passed)\n\
         assert(r.max_error > 1)\n\
         crosscheck('3/2*sin(4*t)', 'D2x + 16*x = 0')\n",
    )
    .expect("script");
    let (code, stdout, stderr) = run(&script, &dir);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        stdout.contains("crosscheck: D2x + 16*x = 0 on [0, 4.712]"),
        "{stdout}"
    );
    assert!(stdout.contains("(pass)"), "{stdout}");
    let _ = std::fs::remove_dir_all(&dir);
}
