//! Architecture checks over the source tree (as rust-analyzer's tidy.rs):
//! every file says what it owns, no `mod.rs`, and layers only use layers
//! before them (DESIGN.md).

use std::path::{Path, PathBuf};

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir)
        .expect("readable source tree")
        .flatten()
    {
        let p = entry.path();
        if p.is_dir() {
            rust_files(&p, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            out.push(p);
        }
    }
}

fn sources() -> Vec<(PathBuf, String)> {
    let mut files = Vec::new();
    rust_files(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("src"),
        &mut files,
    );
    files.sort();
    files
        .into_iter()
        .map(|p| {
            let text = std::fs::read_to_string(&p).expect("utf-8 source");
            (p, text)
        })
        .collect()
}

#[test]
fn every_file_starts_with_a_module_doc() {
    for (path, text) in sources() {
        assert!(
            text.starts_with("//!"),
            "{} must begin with a //! doc saying what it owns",
            path.display()
        );
    }
}

#[test]
fn no_mod_rs() {
    for (path, _) in sources() {
        assert_ne!(
            path.file_name().and_then(|n| n.to_str()),
            Some("mod.rs"),
            "use foo.rs + foo/: {}",
            path.display()
        );
    }
}

/// Layers in dependency order; a file of layer k may use only layers < k.
/// Grading depends only on syntax, cas and ode (DESIGN.md), so it sits
/// below the language, whose `grade` builtin calls it.
const LAYERS: &[&str] = &[
    "os", "budget", "syntax", "diag", "cas", "ode", "numeric", "analysis", "plot", "grade", "lang",
    "session",
];

fn layer_of(path: &Path) -> Option<usize> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let rel = path.strip_prefix(&src).ok()?;
    let first = rel.components().next()?.as_os_str().to_str()?;
    let name = first.trim_end_matches(".rs");
    LAYERS.iter().position(|l| *l == name)
}

#[test]
fn layers_only_reach_down() {
    for (path, text) in sources() {
        let Some(mine) = layer_of(&path) else {
            continue;
        };
        for (k, other) in LAYERS.iter().enumerate() {
            if k <= mine {
                continue;
            }
            let needle = format!("crate::{other}");
            assert!(
                !text.contains(&needle),
                "{} (layer {}) uses {} which is above it",
                path.display(),
                LAYERS[mine],
                other
            );
        }
    }
}

#[test]
fn pest_stays_inside_syntax() {
    for (path, text) in sources() {
        let syntax = LAYERS.iter().position(|l| *l == "syntax");
        if layer_of(&path) == syntax {
            continue;
        }
        assert!(
            !text.contains("pest::"),
            "{} uses pest outside syntax",
            path.display()
        );
    }
}
