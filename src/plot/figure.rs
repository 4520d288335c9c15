//! The figure model: numbered figures, each a grid of axes, each axes a
//! list of series with labels, scales and limits.
//!
//! Owns: MATLAB's state rules — the current figure and axes, `hold`
//! (without it a new plot replaces the axes' series and labels), the colour
//! order advancing per series, `subplot` cells. It must not draw anything;
//! `render` and `braille` read what is here.

use super::range::{axis_range, finite_bounds};
use super::style::{Color, Style, COLOR_ORDER};

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SeriesKind {
    /// Points joined by lines (`plot`).
    Line,
    /// Vertical stems from zero with a marker on top (`stem`).
    Stem,
    /// A staircase (`stairs`).
    Stairs,
}

/// One set of points and how to draw them.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Abscissae.
    pub x: Vec<f64>,
    /// Ordinates, as many as `x`.
    pub y: Vec<f64>,
    /// The style as given; see [`Series::color`].
    pub style: Style,
    /// The colour chosen when the series was added.
    pub color: Color,
    /// Its text in the legend (`DisplayName`).
    pub label: Option<String>,
    /// Line, stem or stairs.
    pub kind: SeriesKind,
}

/// Linear or logarithmic axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Scale {
    /// Linear.
    #[default]
    Linear,
    /// Base-10 logarithmic.
    Log,
}

impl Scale {
    /// Where `v` sits along the axis: itself, or its base-10 logarithm
    /// (NaN for values a log axis cannot show).
    pub fn position(self, v: f64) -> f64 {
        match self {
            Scale::Linear => v,
            Scale::Log if v > 0.0 => v.log10(),
            Scale::Log => f64::NAN,
        }
    }
}

/// How an axis range is chosen.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Limits {
    /// From the data, widened to round ticks (MATLAB's default).
    #[default]
    Auto,
    /// Exactly the data range (`axis tight`).
    Tight,
    /// As given (`axis([a b c d])`, `xlim([a b])`).
    Manual(f64, f64),
}

/// Where the legend goes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LegendLocation {
    /// The corner that hides the fewest points (MATLAB's `'best'`).
    #[default]
    Best,
    /// `'northeast'`
    NorthEast,
    /// `'northwest'`
    NorthWest,
    /// `'southeast'`
    SouthEast,
    /// `'southwest'`
    SouthWest,
}

impl LegendLocation {
    /// The location of a MATLAB `'Location'` value.
    pub fn from_name(name: &str) -> Option<LegendLocation> {
        Some(match name.to_ascii_lowercase().as_str() {
            "best" | "bestoutside" => LegendLocation::Best,
            "northeast" | "northeastoutside" | "north" | "east" | "eastoutside" => {
                LegendLocation::NorthEast
            }
            "northwest" | "northwestoutside" | "west" | "westoutside" => LegendLocation::NorthWest,
            "southeast" | "southeastoutside" | "south" => LegendLocation::SouthEast,
            "southwest" | "southwestoutside" => LegendLocation::SouthWest,
            _ => return None,
        })
    }
}

/// A legend: one entry per series, in order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Legend {
    /// Labels given to `legend(...)`; series past the end have no entry.
    pub labels: Vec<String>,
    /// Where it goes.
    pub location: LegendLocation,
    /// How many series there were when `legend` was called: later ones are
    /// added as MATLAB's `AutoUpdate` adds them (their DisplayName, or
    /// `dataN`).
    pub covered: usize,
}

/// The least and greatest value an axis can show, if any.
pub type Bounds = Option<(f64, f64)>;

/// One set of axes: a panel of a figure.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Axes {
    /// `subplot(rows, cols, p)`: the grid this panel belongs to.
    pub grid: (usize, usize),
    /// First and last cell it spans (1-based, row-major as MATLAB counts).
    pub cells: (usize, usize),
    /// The series, in drawing order.
    pub series: Vec<Series>,
    /// Title text (TeX subset, converted when drawn).
    pub title: Option<String>,
    /// x-axis label.
    pub xlabel: Option<String>,
    /// y-axis label.
    pub ylabel: Option<String>,
    /// Legend, when `legend` was called.
    pub legend: Option<Legend>,
    /// Grid lines (`grid on`).
    pub grid_lines: bool,
    /// `hold on`: new series are added instead of replacing.
    pub hold: bool,
    /// x scale.
    pub xscale: Scale,
    /// y scale.
    pub yscale: Scale,
    /// x range.
    pub xlim: Limits,
    /// y range.
    pub ylim: Limits,
    /// `axis equal`: one unit is as long on both axes.
    pub equal: bool,
    /// Text placed at data coordinates (`text(x, y, str)`).
    pub texts: Vec<(f64, f64, String)>,
    /// Index of the next colour of [`COLOR_ORDER`].
    next_color: usize,
}

impl Axes {
    fn new(grid: (usize, usize), cells: (usize, usize)) -> Axes {
        Axes {
            grid,
            cells,
            ..Axes::default()
        }
    }

    /// Start a new plot: without `hold`, clear what was there (series,
    /// labels, legend, scales and limits, as MATLAB's `NextPlot` =
    /// `'replace'` does); keep the grid and the hold state.
    pub fn prepare(&mut self, xscale: Scale, yscale: Scale) {
        if self.hold {
            if self.series.is_empty() {
                self.xscale = xscale;
                self.yscale = yscale;
            }
            return;
        }
        let keep = (self.grid, self.cells, self.hold, self.grid_lines);
        *self = Axes::new(keep.0, keep.1);
        self.hold = keep.2;
        self.grid_lines = keep.3;
        self.xscale = xscale;
        self.yscale = yscale;
    }

    /// Add a series; a style without a colour takes the next one of the
    /// colour order.
    pub fn add(
        &mut self,
        x: Vec<f64>,
        y: Vec<f64>,
        style: Style,
        kind: SeriesKind,
        label: Option<String>,
    ) {
        let color = style.color.unwrap_or_else(|| {
            let c = COLOR_ORDER[self.next_color % COLOR_ORDER.len()];
            self.next_color += 1;
            c
        });
        self.series.push(Series {
            x,
            y,
            style,
            color,
            label,
            kind,
        });
    }

    /// The finite data bounds each axis can show (positive ones on a log
    /// axis); a stem plot's y bounds include the zero its stems rise from.
    pub fn data_bounds(&self) -> (Bounds, Bounds) {
        let xs = finite_bounds(self.series.iter().flat_map(|s| s.x.iter()), self.xscale);
        let mut ys = finite_bounds(self.series.iter().flat_map(|s| s.y.iter()), self.yscale);
        if self.yscale == Scale::Linear && self.series.iter().any(|s| s.kind == SeriesKind::Stem) {
            ys = ys.map(|(a, b)| (a.min(0.0), b.max(0.0)));
        }
        (xs, ys)
    }

    /// The limits as drawn, `[xmin xmax ymin ymax]` (what `v = axis`
    /// returns), before `axis equal` widens one of them to the box.
    pub fn limits(&self) -> [f64; 4] {
        let (xs, ys) = self.data_bounds();
        let (a, b) = axis_range(xs, self.xscale, self.xlim);
        let (c, d) = axis_range(ys, self.yscale, self.ylim);
        [a, b, c, d]
    }

    /// Whether nothing was drawn or labelled here.
    pub fn is_blank(&self) -> bool {
        self.series.is_empty()
            && self.title.is_none()
            && self.xlabel.is_none()
            && self.ylabel.is_none()
            && self.texts.is_empty()
    }

    /// The legend's entries: (label, series index). Labels from `legend`
    /// come first in series order; series with a `DisplayName` and no
    /// `legend` label follow theirs.
    pub fn legend_entries(&self) -> Vec<(String, usize)> {
        let Some(legend) = &self.legend else {
            return Vec::new();
        };
        self.series
            .iter()
            .enumerate()
            .filter_map(|(k, s)| {
                let given = legend.labels.get(k).cloned().or_else(|| s.label.clone());
                let label = if k < legend.covered {
                    given
                } else {
                    given.or_else(|| Some(format!("data{}", k + 1)))
                };
                label.map(|l| (l, k))
            })
            .collect()
    }
}

/// A figure window: its number, its axes and an overall title.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The number MATLAB shows in its title bar (`figure(3)`).
    pub number: u32,
    /// The panels, in creation order.
    pub axes: Vec<Axes>,
    /// Index of the current axes in `axes`.
    current: usize,
    /// `sgtitle`: a title over every panel.
    pub title: Option<String>,
}

impl Figure {
    fn new(number: u32) -> Figure {
        Figure {
            number,
            axes: Vec::new(),
            current: 0,
            title: None,
        }
    }

    /// The current axes, created (one panel filling the figure) if none.
    pub fn current_axes(&mut self) -> &mut Axes {
        if self.axes.is_empty() {
            self.axes.push(Axes::new((1, 1), (1, 1)));
            self.current = 0;
        }
        let k = self.current.min(self.axes.len() - 1);
        &mut self.axes[k]
    }

    /// `subplot(rows, cols, p)` (or cells `first..=last`): select that
    /// panel, creating it; panels of another grid that overlap it are
    /// deleted, as MATLAB deletes overlapped axes.
    pub fn subplot(&mut self, grid: (usize, usize), cells: (usize, usize)) {
        if let Some(k) = self
            .axes
            .iter()
            .position(|a| a.grid == grid && a.cells == cells)
        {
            self.current = k;
            return;
        }
        let rect = cell_rect(grid, cells);
        self.axes.retain(|a| {
            let other = cell_rect(a.grid, a.cells);
            !(other.0 < rect.1 && rect.0 < other.1 && other.2 < rect.3 && rect.2 < other.3)
        });
        self.axes.push(Axes::new(grid, cells));
        self.current = self.axes.len() - 1;
    }

    /// `clf`: remove every panel.
    pub fn clear(&mut self) {
        self.axes.clear();
        self.current = 0;
        self.title = None;
    }

    /// Whether there is nothing to draw.
    pub fn is_blank(&self) -> bool {
        self.title.is_none() && self.axes.iter().all(Axes::is_blank)
    }
}

/// The fraction of the figure a panel covers: (x0, x1, y0, y1) in 0..1,
/// y downwards.
pub(crate) fn cell_rect(grid: (usize, usize), cells: (usize, usize)) -> (f64, f64, f64, f64) {
    let (rows, cols) = (grid.0.max(1), grid.1.max(1));
    let pos = |p: usize| {
        let p = p.max(1) - 1;
        (p / cols, p % cols)
    };
    let (r0, c0) = pos(cells.0);
    let (r1, c1) = pos(cells.1);
    let (rlo, rhi) = (r0.min(r1), r0.max(r1) + 1);
    let (clo, chi) = (c0.min(c1), c0.max(c1) + 1);
    (
        clo as f64 / cols as f64,
        chi as f64 / cols as f64,
        rlo as f64 / rows as f64,
        rhi as f64 / rows as f64,
    )
}

/// Every open figure and which one is current.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Figures {
    open: Vec<Figure>,
    current: Option<usize>,
    /// Set whenever a figure changes; the REPL clears it after drawing.
    changed: bool,
}

impl Figures {
    /// The open figures, in creation order.
    pub fn open(&self) -> &[Figure] {
        &self.open
    }

    /// `figure`: a new figure numbered one past the largest open.
    pub fn new_figure(&mut self) -> u32 {
        let n = self.open.iter().map(|f| f.number).max().unwrap_or(0) + 1;
        self.select(n);
        n
    }

    /// `figure(n)`: make figure n current, creating it.
    pub fn select(&mut self, number: u32) {
        self.changed = true;
        if let Some(k) = self.open.iter().position(|f| f.number == number) {
            self.current = Some(k);
        } else {
            self.open.push(Figure::new(number));
            self.current = Some(self.open.len() - 1);
        }
    }

    /// The current figure, created (figure 1) if none is open.
    pub fn current(&mut self) -> &mut Figure {
        self.changed = true;
        let k = match self.current {
            Some(k) if k < self.open.len() => k,
            _ => {
                self.new_figure();
                self.open.len() - 1
            }
        };
        self.current = Some(k);
        &mut self.open[k]
    }

    /// The current figure's number (`gcf`), creating figure 1 if none.
    pub fn current_number(&mut self) -> u32 {
        self.current().number
    }

    /// The figure with this number, if open.
    pub fn get(&self, number: u32) -> Option<&Figure> {
        self.open.iter().find(|f| f.number == number)
    }

    /// The current axes of the current figure.
    pub fn current_axes(&mut self) -> &mut Axes {
        self.current().current_axes()
    }

    /// `close(n)`: whether it was open.
    pub fn close(&mut self, number: u32) -> bool {
        let Some(k) = self.open.iter().position(|f| f.number == number) else {
            return false;
        };
        self.open.remove(k);
        self.current = if self.open.is_empty() {
            None
        } else {
            Some(self.open.len() - 1)
        };
        self.changed = true;
        true
    }

    /// `close all`.
    pub fn close_all(&mut self) {
        self.open.clear();
        self.current = None;
        self.changed = true;
    }

    /// Whether anything changed since the last call (and reset the flag).
    pub fn take_changed(&mut self) -> bool {
        std::mem::take(&mut self.changed)
    }

    /// The current figure without creating one.
    pub fn peek_current(&self) -> Option<&Figure> {
        self.current.and_then(|k| self.open.get(k))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::style::Style;

    fn line(ax: &mut Axes) {
        ax.add(
            vec![0.0, 1.0],
            vec![0.0, 1.0],
            Style::default(),
            SeriesKind::Line,
            None,
        );
    }

    #[test]
    fn plot_replaces_unless_held_and_colours_advance() {
        let mut figs = Figures::default();
        let ax = figs.current_axes();
        ax.prepare(Scale::Linear, Scale::Linear);
        line(ax);
        ax.title = Some("one".into());
        ax.prepare(Scale::Linear, Scale::Log);
        line(ax);
        assert_eq!(ax.series.len(), 1);
        assert_eq!(ax.title, None, "a new plot resets the labels, as MATLAB's");
        assert_eq!(ax.series[0].color, COLOR_ORDER[0]);
        ax.hold = true;
        ax.prepare(Scale::Linear, Scale::Linear);
        line(ax);
        assert_eq!(ax.series.len(), 2);
        assert_eq!(ax.series[1].color, COLOR_ORDER[1]);
        assert_eq!(ax.yscale, Scale::Log, "hold keeps the scale");
        assert_eq!(figs.open().len(), 1);
        assert_eq!(figs.current_number(), 1);
    }

    #[test]
    fn figures_number_and_close() {
        let mut figs = Figures::default();
        assert_eq!(figs.new_figure(), 1);
        figs.select(5);
        assert_eq!(figs.new_figure(), 6);
        assert!(figs.close(5));
        assert!(!figs.close(5));
        assert_eq!(figs.open().len(), 2);
        figs.close_all();
        assert!(figs.open().is_empty());
        assert_eq!(figs.current_number(), 1);
    }

    #[test]
    fn subplots_select_and_overlap() {
        let mut fig = Figure::new(1);
        fig.subplot((2, 3), (1, 1));
        fig.subplot((2, 3), (6, 6));
        assert_eq!(fig.axes.len(), 2);
        fig.subplot((2, 3), (1, 1));
        assert_eq!(fig.axes.len(), 2, "selecting an existing panel keeps it");
        // A 2-by-1 grid's top panel covers the 2-by-3 grid's first row.
        fig.subplot((2, 1), (1, 1));
        assert_eq!(fig.axes.len(), 2);
        assert_eq!(cell_rect((2, 3), (6, 6)), (2.0 / 3.0, 1.0, 0.5, 1.0));
        assert_eq!(cell_rect((2, 2), (1, 2)), (0.0, 1.0, 0.0, 0.5));
    }
}
