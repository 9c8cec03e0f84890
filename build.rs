//! Stamps the engine with the git commit it was built from, as
//! `NESTEDQ_COMMIT` (`git rev-parse --short HEAD`), or "unknown" where git or
//! the repository is absent (a crate tarball, a copied tree). Read by
//! `nestedq::version`; the engine's behaviour does not depend on it.
use std::path::PathBuf;
use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git").args(args).output().ok()?;
    let text = String::from_utf8(out.stdout).ok()?;
    let text = text.trim();
    (out.status.success() && !text.is_empty()).then(|| text.to_string())
}

fn main() {
    let commit = git(&["rev-parse", "--short", "HEAD"])
        .filter(|c| c.chars().all(|ch| ch.is_ascii_hexdigit()))
        .unwrap_or_else(|| "unknown".into());
    println!("cargo:rustc-env=NESTEDQ_COMMIT={commit}");
    // Re-run when HEAD moves: HEAD itself, the branch it names and the packed
    // refs (paths as git resolves them, worktrees included). Without git, only
    // when this script changes.
    println!("cargo:rerun-if-changed=build.rs");
    let mut watch = vec![git(&["rev-parse", "--git-path", "HEAD"]), git(&["rev-parse", "--git-path", "packed-refs"])];
    if let Some(branch) = git(&["symbolic-ref", "-q", "HEAD"]) {
        watch.push(git(&["rev-parse", "--git-path", &branch]));
    }
    for path in watch.into_iter().flatten() {
        let path = PathBuf::from(path);
        if path.exists() {
            println!("cargo:rerun-if-changed={}", path.display());
        }
    }
}
