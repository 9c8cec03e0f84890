//! Progress bars on stderr, drawn only when stderr is a terminal (so logs,
//! pipes and CI stay clean).

use std::io::IsTerminal;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// Where bars go: stderr if it is a terminal, nowhere otherwise.
pub fn target() -> ProgressDrawTarget {
    if std::io::stderr().is_terminal() { ProgressDrawTarget::stderr() } else { ProgressDrawTarget::hidden() }
}

/// A bar counting `total` primitive steps, labelled `label`.
pub fn steps(label: &str, total: u64) -> ProgressBar {
    ProgressBar::with_draw_target(Some(total), target())
        .with_style(
            ProgressStyle::with_template("{prefix} [{bar:30}] {human_pos}/{human_len} steps {elapsed} (eta {eta})")
                .expect("the template is valid")
                .progress_chars("=> "),
        )
        .with_prefix(label.to_string())
}
