//! What every plot the project draws shares: its font (DejaVu Sans, shipped with the project:
//! see its license file), registered once with the plotting crate before the first label.
//! A run's plots (`sim`) and a campaign's (`campaign::report`) draw with it.

use plotters::style::{register_font, FontStyle};

const FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// Registers the font as `sans-serif`, once per process.
pub(crate) fn ensure_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are valid TrueType; a failure would only lose the labels.
        let _ = register_font("sans-serif", FontStyle::Normal, FONT);
    });
}
