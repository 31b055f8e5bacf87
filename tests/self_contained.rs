//! The project refers only to itself: no file names a document outside the repository, and
//! every relative link of the README and `docs/` reaches a file that exists.

use std::path::{Path, PathBuf};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Source, graph, shader, manifest and documentation files, `target/` and dot folders left out.
fn project_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let path = entry.expect("directory entry").path();
        let name = path
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or_default();
        // node_modules: the browser tests' installed packages; dist: the built page.
        if name.starts_with('.') || ["target", "out", "node_modules", "dist"].contains(&name) {
            continue;
        }
        if path.is_dir() {
            project_files(&path, out);
        } else if matches!(
            path.extension().and_then(|e| e.to_str()),
            Some("rs" | "ron" | "wgsl" | "md" | "toml")
        ) {
            out.push(path);
        }
    }
}

#[test]
fn no_file_names_a_document_outside_the_repository() {
    // Spelt in pieces so that this file does not match itself.
    let outside = [["TECHNIQUE", ".md"].concat(), ["../", "shared/"].concat()];
    let mut files = Vec::new();
    project_files(Path::new(ROOT), &mut files);
    assert!(files.len() > 100, "only {} files found", files.len());
    let mut found = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).unwrap_or_default();
        for (i, line) in text.lines().enumerate() {
            if outside.iter().any(|o| line.contains(o.as_str())) {
                found.push(format!("{}:{}: {line}", file.display(), i + 1));
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

/// The targets of `](target)` links in a Markdown text, anchors and web links left out.
fn relative_links(text: &str) -> Vec<String> {
    text.split("](")
        .skip(1)
        .filter_map(|rest| rest.split(')').next())
        .map(|target| target.split('#').next().unwrap_or_default().to_owned())
        .filter(|t| !t.is_empty() && !t.contains("://"))
        .collect()
}

#[test]
fn every_relative_link_of_the_docs_reaches_a_file() {
    let root = Path::new(ROOT);
    let mut pages = vec![root.join("README.md")];
    for entry in std::fs::read_dir(root.join("docs")).expect("docs/") {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "md") {
            pages.push(path);
        }
    }
    assert!(
        pages.len() >= 9,
        "README and the eight docs pages: {pages:?}"
    );
    let mut broken = Vec::new();
    let mut links = 0;
    for page in &pages {
        let text = std::fs::read_to_string(page).expect("page");
        let base = page.parent().expect("a folder");
        for target in relative_links(&text) {
            links += 1;
            if !base.join(&target).exists() {
                broken.push(format!("{}: {target}", page.display()));
            }
        }
    }
    assert!(links > 20, "only {links} links");
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}
