//! Figures as data, and their renderings: SVG and PNG files, and an inline
//! Unicode (braille) sketch for the terminal.
//!
//! Owns: the figure model MATLAB's plotting commands build ([`Figures`] →
//! [`Figure`] → [`Axes`] → [`Series`]), line specs, the TeX subset of
//! labels, axis ranges and ticks, and writing figure files atomically.
//!
//! It must never know the language: the `plot` builtins translate values
//! into the calls here, and nothing here reads a `Value`. Rendering uses
//! plotters with an embedded font (`assets/DejaVuSans-subset.ttf`), so it
//! needs nothing installed.
//!
//! Data flow: `plot(t, x, 'r--')` → `lang::builtins::graphics` →
//! [`Figures::current_axes`] + [`Axes::add`] → at the end of a run,
//! [`save`] → [`render::svg`] / [`render::png`] → a file.

pub mod braille;
mod export;
mod figure;
pub mod range;
pub mod render;
mod style;
pub mod tex;

pub use export::{save, Format};
pub use figure::{
    Axes, Figure, Figures, Legend, LegendLocation, Limits, Scale, Series, SeriesKind,
};
pub use style::{Color, LineKind, Marker, Style, StyleError, COLOR_ORDER};

/// Why a figure could not be drawn or saved.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PlotError {
    /// The renderer failed (a bug, or a figure too large to draw).
    #[error("cannot draw the figure: {0}")]
    Render(String),
    /// Writing the file failed.
    #[error("cannot write {path}: {message}")]
    Write {
        /// The file.
        path: String,
        /// What the system said.
        message: String,
    },
    /// The file name's extension names no format odelab writes.
    #[error("cannot save as '{0}': use a .svg or .png file name")]
    Format(String),
}
