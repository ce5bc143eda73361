//! The commands' progress bars: on stderr, in indicatif's template syntax, and only where someone
//! can see them.

use std::io::IsTerminal;

/// A bar over `len` steps drawn with `template`, or None where it would not be seen (stderr is
/// not a terminal, or `shown` is false, e.g. with `--json`). Callers update it through the
/// `Option`, so a run without a bar pays nothing per update.
pub fn bar(len: u64, template: &str, shown: bool) -> Option<indicatif::ProgressBar> {
    if !shown || !std::io::stderr().is_terminal() {
        return None;
    }
    let b = indicatif::ProgressBar::new(len);
    b.set_style(
        indicatif::ProgressStyle::with_template(template).unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    Some(b)
}

/// Sets the position of a bar of [`bar`], if there is one.
pub fn set(b: &Option<indicatif::ProgressBar>, pos: u64) {
    if let Some(b) = b {
        b.set_position(pos);
    }
}

/// Takes a bar of [`bar`] off the terminal, if there is one.
pub fn clear(b: Option<indicatif::ProgressBar>) {
    if let Some(b) = b {
        b.finish_and_clear();
    }
}
