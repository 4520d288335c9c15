//! An inline sketch of a figure for the terminal, in Unicode braille: each
//! character cell holds 2×4 dots, so a 64×16 cell panel is a 128×64 dot
//! canvas. The REPL prints it after a command that changed the figure.
//!
//! Owns: the dot canvas and its text frame (title, y range at the left, x
//! range below, a one-line legend). It must not touch files or terminals;
//! it returns a `String`, plain or with ANSI colours.

use super::figure::{Axes, Figure, Scale};
use super::range;
use super::style::{Color, LineKind};
use super::tex;

/// Width of one panel, in character cells.
pub const COLS: usize = 64;
/// Height of one panel, in character cells.
pub const ROWS: usize = 16;

/// The figure's panels, one below the other.
pub fn render(fig: &Figure, color: bool) -> String {
    let mut out = String::new();
    if let Some(t) = &fig.title {
        out.push_str(&tex::label(t));
        out.push('\n');
    }
    for ax in &fig.axes {
        out.push_str(&panel(ax, color));
    }
    out
}

struct Canvas {
    /// One bit per dot, row-major over (COLS*2) × (ROWS*4).
    dots: Vec<u8>,
    /// The series that last set each cell (for colour).
    owner: Vec<Option<usize>>,
}

impl Canvas {
    fn new() -> Canvas {
        Canvas {
            dots: vec![0; COLS * ROWS],
            owner: vec![None; COLS * ROWS],
        }
    }

    fn set(&mut self, x: i64, y: i64, series: usize) {
        let (w, h) = ((COLS * 2) as i64, (ROWS * 4) as i64);
        if x < 0 || y < 0 || x >= w || y >= h {
            return;
        }
        let (cx, cy) = (x as usize / 2, y as usize / 4);
        let (dx, dy) = (x as usize % 2, y as usize % 4);
        // Braille dot numbering: columns 1-2-3-7 and 4-5-6-8.
        const BITS: [[u8; 4]; 2] = [[0x01, 0x02, 0x04, 0x40], [0x08, 0x10, 0x20, 0x80]];
        self.dots[cy * COLS + cx] |= BITS[dx][dy];
        self.owner[cy * COLS + cx] = Some(series);
    }

    fn line(&mut self, a: (f64, f64), b: (f64, f64), series: usize) {
        let steps = (b.0 - a.0)
            .abs()
            .max((b.1 - a.1).abs())
            .ceil()
            .clamp(1.0, 4096.0) as usize;
        for k in 0..=steps {
            let f = k as f64 / steps as f64;
            let x = a.0 + (b.0 - a.0) * f;
            let y = a.1 + (b.1 - a.1) * f;
            self.set(x.round() as i64, y.round() as i64, series);
        }
    }
}

fn ansi(c: Color) -> String {
    format!("\x1b[38;2;{};{};{}m", c.0, c.1, c.2)
}

fn panel(ax: &Axes, color: bool) -> String {
    let tf = |v: f64, s: Scale| s.position(v);
    let [xlo, xhi, ylo, yhi] = ax.limits();
    let (w, h) = ((COLS * 2 - 1) as f64, (ROWS * 4 - 1) as f64);
    // In halves: `hi - lo` overflows for ranges near ±1.8e308.
    let frac = |v: f64, lo: f64, hi: f64, s: Scale| {
        let (v, lo, hi) = (tf(v, s) / 2.0, tf(lo, s) / 2.0, tf(hi, s) / 2.0);
        (v - lo) / (hi - lo)
    };
    let map = |x: f64, y: f64| {
        let px = frac(x, xlo, xhi, ax.xscale) * w;
        let py = h - frac(y, ylo, yhi, ax.yscale) * h;
        (px, py)
    };
    let mut canvas = Canvas::new();
    for (k, s) in ax.series.iter().enumerate() {
        let mut last: Option<(f64, f64)> = None;
        for (&x, &y) in s.x.iter().zip(&s.y) {
            let p = map(x, y);
            if !(p.0.is_finite() && p.1.is_finite()) || p.0.abs() > 1e6 || p.1.abs() > 1e6 {
                last = None;
                continue;
            }
            match last {
                Some(a) if s.style.line != LineKind::None => canvas.line(a, p, k),
                _ => canvas.set(p.0.round() as i64, p.1.round() as i64, k),
            }
            last = Some(p);
        }
    }
    let label = |v: f64, lo: f64, hi: f64, s: Scale| {
        range::tick_label(v, range::nice_step(range::width(lo, hi), 6), s)
    };
    let (ytop, ybot) = (
        label(yhi, ylo, yhi, ax.yscale),
        label(ylo, ylo, yhi, ax.yscale),
    );
    let margin = ytop.chars().count().max(ybot.chars().count());
    let mut out = String::new();
    if let Some(t) = &ax.title {
        out.push_str(&format!("{:margin$}  {}\n", "", tex::label(t)));
    }
    for row in 0..ROWS {
        let tag = match row {
            0 => ytop.clone(),
            r if r == ROWS - 1 => ybot.clone(),
            _ => String::new(),
        };
        out.push_str(&format!("{tag:>margin$} │"));
        let mut current: Option<usize> = None;
        for col in 0..COLS {
            let bits = canvas.dots[row * COLS + col];
            let owner = canvas.owner[row * COLS + col];
            if color && bits != 0 && owner != current {
                if let Some(s) = owner.and_then(|k| ax.series.get(k)) {
                    out.push_str(&ansi(s.color));
                }
                current = owner;
            }
            out.push(char::from_u32(0x2800 + bits as u32).unwrap_or(' '));
        }
        if color && current.is_some() {
            out.push_str("\x1b[0m");
        }
        out.push('\n');
    }
    let (xl, xr) = (
        label(xlo, xlo, xhi, ax.xscale),
        label(xhi, xlo, xhi, ax.xscale),
    );
    let gap = (COLS + 1).saturating_sub(xl.chars().count() + xr.chars().count());
    out.push_str(&format!("{:margin$} └{}\n", "", "─".repeat(COLS)));
    out.push_str(&format!("{:margin$}  {xl}{:gap$}{xr}\n", "", ""));
    let mut foot = Vec::new();
    if let Some(x) = &ax.xlabel {
        foot.push(format!("x: {}", tex::label(x)));
    }
    if let Some(y) = &ax.ylabel {
        foot.push(format!("y: {}", tex::label(y)));
    }
    let entries = ax.legend_entries();
    if !entries.is_empty() {
        let items: Vec<String> = entries
            .iter()
            .map(|(l, k)| match (color, ax.series.get(*k)) {
                (true, Some(s)) => format!("{}━━\x1b[0m {}", ansi(s.color), tex::label(l)),
                _ => tex::label(l),
            })
            .collect();
        foot.push(items.join("  "));
    }
    if !foot.is_empty() {
        out.push_str(&format!("{:margin$}  {}\n", "", foot.join("   ")));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::{Figures, SeriesKind, Style};

    #[test]
    fn a_rising_line_fills_the_diagonal() {
        let mut figs = Figures::default();
        let ax = figs.current_axes();
        ax.add(
            vec![0.0, 1.0],
            vec![0.0, 1.0],
            Style::default(),
            SeriesKind::Line,
            None,
        );
        ax.title = Some("\\theta".into());
        let text = render(figs.peek_current().unwrap(), false);
        let lines: Vec<&str> = text.lines().collect();
        assert!(lines[0].ends_with("θ"));
        // Bottom-left and top-right cells carry dots; top-left does not.
        let top: Vec<char> = lines[1].chars().collect();
        let bottom: Vec<char> = lines[ROWS].chars().collect();
        assert_ne!(*top.last().unwrap(), '\u{2800}');
        assert_eq!(top[top.len() - COLS], '\u{2800}');
        assert_ne!(bottom[bottom.len() - COLS], '\u{2800}');
        assert!(text.contains("└"));
    }
}
