//! Drawing a figure to SVG text or PNG bytes.
//!
//! Owns: the layout of panels, axes, ticks, labels, legends, and the
//! mapping from data to pixels (linear or log10), with every line clipped
//! to its plot box. plotters supplies the two backends and text drawn with
//! the embedded DejaVu Sans subset; the coordinate work is done here so
//! that lines are clipped, non-finite points break a line as in MATLAB, and
//! ticks come from [`super::range`].
//!
//! It must not change the figure, and must not fail on any data: empty
//! axes, NaN, Inf, a constant series or non-positive values on a log axis
//! all draw something sensible.

use plotters::backend::{DrawingBackend, PixelFormat, RGBPixel};
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters::style::{FontStyle, FontTransform, RGBColor, ShapeStyle};

use super::figure::{cell_rect, Axes, Figure, LegendLocation, Limits, Scale, SeriesKind};
use super::range;
use super::style::{Color as PlotColor, LineKind, Marker};
use super::tex;
use super::PlotError;

const FONT_BYTES: &[u8] = include_bytes!("../../assets/DejaVuSans-subset.ttf");
const FONT: &str = "sans-serif";

/// Register the embedded font with plotters once per process.
fn ensure_font() -> Result<(), PlotError> {
    static REGISTERED: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    let ok = *REGISTERED.get_or_init(|| {
        plotters::style::register_font(FONT, FontStyle::Normal, FONT_BYTES).is_ok()
    });
    if ok {
        Ok(())
    } else {
        Err(PlotError::Render(
            "the embedded font could not be read".into(),
        ))
    }
}

/// The pixel size a figure is drawn at: 800×600, larger for many panels.
pub fn size(fig: &Figure) -> (u32, u32) {
    let rows = fig
        .axes
        .iter()
        .map(|a| a.grid.0)
        .max()
        .unwrap_or(1)
        .clamp(1, 8);
    let cols = fig
        .axes
        .iter()
        .map(|a| a.grid.1)
        .max()
        .unwrap_or(1)
        .clamp(1, 8);
    let w = (380 * cols as u32).clamp(800, 1600);
    let h = (300 * rows as u32).clamp(600, 1600);
    (w, h)
}

/// The figure as an SVG document.
pub fn svg(fig: &Figure) -> Result<String, PlotError> {
    ensure_font()?;
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size(fig)).into_drawing_area();
        draw_figure(fig, &root, false)?;
        root.present().map_err(render_error)?;
    }
    Ok(text)
}

/// The figure as a PNG file's bytes.
pub fn png(fig: &Figure) -> Result<Vec<u8>, PlotError> {
    ensure_font()?;
    let (w, h) = size(fig);
    let mut pixels = vec![255u8; w as usize * h as usize * RGBPixel::PIXEL_SIZE];
    {
        let root = BitMapBackend::with_buffer(&mut pixels, (w, h)).into_drawing_area();
        draw_figure(fig, &root, true)?;
        root.present().map_err(render_error)?;
    }
    let mut out = Vec::new();
    {
        let mut encoder = png::Encoder::new(&mut out, w, h);
        encoder.set_color(png::ColorType::Rgb);
        encoder.set_depth(png::BitDepth::Eight);
        let mut writer = encoder
            .write_header()
            .map_err(|e| PlotError::Render(e.to_string()))?;
        writer
            .write_image_data(&pixels)
            .map_err(|e| PlotError::Render(e.to_string()))?;
    }
    Ok(out)
}

fn render_error<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Render(e.to_string())
}

type Area<DB> = DrawingArea<DB, Shift>;

fn rgb(c: PlotColor) -> RGBColor {
    RGBColor(c.0, c.1, c.2)
}

const AXIS: RGBColor = RGBColor(38, 38, 38);
const GRID: RGBColor = RGBColor(223, 223, 223);
const MINOR_GRID: RGBColor = RGBColor(240, 240, 240);

fn font(size: u32) -> TextStyle<'static> {
    (FONT, size).into_font().color(&AXIS)
}

fn draw_figure<DB: DrawingBackend>(
    fig: &Figure,
    root: &Area<DB>,
    raster: bool,
) -> Result<(), PlotError> {
    root.fill(&WHITE).map_err(render_error)?;
    let (w, h) = root.dim_in_pixel();
    let mut top = 0i32;
    if let Some(title) = &fig.title {
        let style = font(20).pos(Pos::new(HPos::Center, VPos::Top));
        root.draw_text(&tex::label(title), &style, (w as i32 / 2, 8))
            .map_err(render_error)?;
        top = 36;
    }
    for ax in &fig.axes {
        let (x0, x1, y0, y1) = cell_rect(ax.grid, ax.cells);
        let body_h = (h as i32 - top) as f64;
        let panel = Rect {
            x0: x0 * w as f64,
            x1: x1 * w as f64,
            y0: top as f64 + y0 * body_h,
            y1: top as f64 + y1 * body_h,
        };
        draw_axes(ax, root, panel, raster)?;
    }
    Ok(())
}

/// A rectangle in pixels (y downwards).
#[derive(Debug, Clone, Copy)]
struct Rect {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl Rect {
    fn contains(&self, (x, y): (f64, f64)) -> bool {
        x >= self.x0 - 0.5 && x <= self.x1 + 0.5 && y >= self.y0 - 0.5 && y <= self.y1 + 0.5
    }
}

/// Data → pixel for one axis.
#[derive(Debug, Clone, Copy)]
struct AxisMap {
    lo: f64,
    hi: f64,
    scale: Scale,
    p0: f64,
    p1: f64,
}

impl AxisMap {
    fn t(&self, v: f64) -> f64 {
        self.scale.position(v)
    }

    fn px(&self, v: f64) -> f64 {
        let (a, b) = (self.t(self.lo), self.t(self.hi));
        // In halves: `b - a` overflows for ranges near ±1.8e308.
        let f = (self.t(v) / 2.0 - a / 2.0) / (b / 2.0 - a / 2.0);
        self.p0 + f * (self.p1 - self.p0)
    }
}

/// Both axes' ranges as drawn.
fn ranges(ax: &Axes, plot: Rect) -> (AxisMap, AxisMap) {
    let [mut xlo, mut xhi, mut ylo, mut yhi] = ax.limits();
    if ax.equal && ax.xscale == Scale::Linear && ax.yscale == Scale::Linear {
        // One data unit as many pixels on both axes: widen the axis that
        // has fewer pixels per unit's span (in halves, and clamped, so
        // that ranges near ±1.8e308 stay finite).
        let (pw, ph) = (plot.x1 - plot.x0, plot.y1 - plot.y0);
        let (ux, uy) = (range::width(xlo, xhi) / pw, range::width(ylo, yhi) / ph);
        let widen = |lo: f64, hi: f64, half: f64| {
            let mid = lo / 2.0 + hi / 2.0;
            let (a, b) = (
                (mid - half).clamp(-f64::MAX, f64::MAX),
                (mid + half).clamp(-f64::MAX, f64::MAX),
            );
            if a < b {
                (a, b)
            } else {
                (lo, hi)
            }
        };
        if ux > uy {
            (ylo, yhi) = widen(ylo, yhi, ux * ph / 2.0);
        } else {
            (xlo, xhi) = widen(xlo, xhi, uy * pw / 2.0);
        }
    }
    (
        AxisMap {
            lo: xlo,
            hi: xhi,
            scale: ax.xscale,
            p0: plot.x0,
            p1: plot.x1,
        },
        AxisMap {
            lo: ylo,
            hi: yhi,
            scale: ax.yscale,
            p0: plot.y1,
            p1: plot.y0,
        },
    )
}

fn to_px(p: (f64, f64)) -> (i32, i32) {
    (p.0.round() as i32, p.1.round() as i32)
}

fn draw_axes<DB: DrawingBackend>(
    ax: &Axes,
    root: &Area<DB>,
    panel: Rect,
    raster: bool,
) -> Result<(), PlotError> {
    let title_h = if ax.title.is_some() { 34.0 } else { 14.0 };
    let xlabel_h = if ax.xlabel.is_some() { 52.0 } else { 30.0 };
    let ylabel_w = if ax.ylabel.is_some() { 78.0 } else { 56.0 };
    let plot = Rect {
        x0: panel.x0 + ylabel_w,
        x1: panel.x1 - 22.0,
        y0: panel.y0 + title_h,
        y1: panel.y1 - xlabel_h,
    };
    if plot.x1 - plot.x0 < 20.0 || plot.y1 - plot.y0 < 20.0 {
        return Ok(());
    }
    let (xm, mut ym) = ranges(ax, plot);
    let legend = legend_layout(ax, root, plot, &xm, &mut ym);
    let e = render_error;
    let line = |a: (f64, f64), b: (f64, f64), color: RGBColor| {
        root.draw(&PathElement::new(
            vec![to_px(a), to_px(b)],
            color.stroke_width(1),
        ))
        .map_err(e)
    };
    // Grid lines, under everything.
    let xticks = range::ticks(xm.lo, xm.hi, xm.scale);
    let yticks = range::ticks(ym.lo, ym.hi, ym.scale);
    if ax.grid_lines {
        for (m, ticks, vertical) in [(&xm, &xticks, true), (&ym, &yticks, false)] {
            if m.scale == Scale::Log {
                for v in minor_log_ticks(m.lo, m.hi) {
                    let p = m.px(v);
                    if vertical {
                        line((p, plot.y0), (p, plot.y1), MINOR_GRID)?;
                    } else {
                        line((plot.x0, p), (plot.x1, p), MINOR_GRID)?;
                    }
                }
            }
            for &v in ticks.iter() {
                let p = m.px(v);
                if vertical {
                    line((p, plot.y0), (p, plot.y1), GRID)?;
                } else {
                    line((plot.x0, p), (plot.x1, p), GRID)?;
                }
            }
        }
    }
    // The series, clipped to the box.
    for s in &ax.series {
        draw_series(root, s, &xm, &ym, plot)?;
    }
    // The box, ticks and their labels.
    root.draw(&Rectangle::new(
        [to_px((plot.x0, plot.y0)), to_px((plot.x1, plot.y1))],
        AXIS.stroke_width(1),
    ))
    .map_err(e)?;
    let tick_font = font(13);
    let xstep = step_of(&xticks);
    for &v in &xticks {
        let p = xm.px(v);
        line((p, plot.y1), (p, plot.y1 - 5.0), AXIS)?;
        let style = tick_font.pos(Pos::new(HPos::Center, VPos::Top));
        root.draw_text(
            &range::tick_label(v, xstep, xm.scale),
            &style,
            to_px((p, plot.y1 + 5.0)),
        )
        .map_err(e)?;
    }
    let ystep = step_of(&yticks);
    for &v in &yticks {
        let p = ym.px(v);
        line((plot.x0, p), (plot.x0 + 5.0, p), AXIS)?;
        let style = tick_font.pos(Pos::new(HPos::Right, VPos::Center));
        root.draw_text(
            &range::tick_label(v, ystep, ym.scale),
            &style,
            to_px((plot.x0 - 6.0, p)),
        )
        .map_err(e)?;
    }
    let mid_x = (plot.x0 + plot.x1) / 2.0;
    let mid_y = (plot.y0 + plot.y1) / 2.0;
    if let Some(text) = &ax.xlabel {
        let style = font(15).pos(Pos::new(HPos::Center, VPos::Top));
        root.draw_text(&tex::label(text), &style, to_px((mid_x, plot.y1 + 26.0)))
            .map_err(e)?;
    }
    if let Some(text) = &ax.ylabel {
        let text = tex::label(text);
        if raster {
            vertical_raster_text(root, &text, 15, (panel.x0 + 16.0, mid_y))?;
        } else {
            let style = font(15)
                .transform(FontTransform::Rotate270)
                .pos(Pos::new(HPos::Center, VPos::Top));
            root.draw_text(&text, &style, to_px((panel.x0 + 8.0, mid_y)))
                .map_err(e)?;
        }
    }
    if let Some(text) = &ax.title {
        let style = font(17).pos(Pos::new(HPos::Center, VPos::Bottom));
        root.draw_text(&tex::label(text), &style, to_px((mid_x, plot.y0 - 8.0)))
            .map_err(e)?;
    }
    for (x, y, text) in &ax.texts {
        let p = (xm.px(*x), ym.px(*y));
        if p.0.is_finite() && p.1.is_finite() && plot.contains(p) {
            let style = font(13).pos(Pos::new(HPos::Left, VPos::Center));
            root.draw_text(&tex::label(text), &style, to_px(p))
                .map_err(e)?;
        }
    }
    match legend {
        Some(layout) => draw_legend(ax, root, &layout),
        None => Ok(()),
    }
}

/// Text reading upwards, centred at `at`, on a raster: drawn level into a
/// scratch bitmap, then copied a quarter-turn anticlockwise, pixel by
/// pixel with its coverage as opacity (the bitmap backend draws rotated
/// glyphs level).
fn vertical_raster_text<DB: DrawingBackend>(
    root: &Area<DB>,
    text: &str,
    size: u32,
    at: (f64, f64),
) -> Result<(), PlotError> {
    let style = font(size);
    let (tw, th) = root
        .estimate_text_size(text, &style)
        .map_err(render_error)?;
    let (bw, bh) = ((tw + 6).min(4000), th + 8);
    let mut scratch = vec![255u8; bw as usize * bh as usize * 3];
    {
        let tmp = BitMapBackend::with_buffer(&mut scratch, (bw, bh)).into_drawing_area();
        tmp.draw_text(text, &style.pos(Pos::new(HPos::Left, VPos::Top)), (3, 3))
            .map_err(render_error)?;
        tmp.present().map_err(render_error)?;
    }
    let (cx, cy) = (at.0.round() as i32, at.1.round() as i32);
    for y in 0..bh as i32 {
        for x in 0..bw as i32 {
            let v = scratch[(y as usize * bw as usize + x as usize) * 3];
            if v < 250 {
                let coverage = f64::from(255 - v) / f64::from(255 - AXIS.0);
                let p = (cx - bh as i32 / 2 + y, cy + bw as i32 / 2 - x);
                root.draw_pixel(p, &AXIS.mix(coverage.min(1.0)))
                    .map_err(render_error)?;
            }
        }
    }
    Ok(())
}

fn step_of(ticks: &[f64]) -> f64 {
    match ticks {
        [a, b, ..] => (b - a).abs(),
        _ => 1.0,
    }
}

/// 2·10^k … 9·10^k inside the range: the light lines of a log grid.
fn minor_log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let (a, b) = (lo.log10().floor(), hi.log10().ceil());
    if !(a.is_finite() && b.is_finite()) || b - a > 12.0 {
        return Vec::new();
    }
    let (a, b) = (a as i32, b as i32);
    (a..b)
        .flat_map(|k| (2..10).map(move |m| m as f64 * 10f64.powi(k)))
        .filter(|v| *v > lo && *v < hi)
        .collect()
}

/// Stroke width in pixels of a line width in points.
fn stroke(width: f64) -> u32 {
    (width * 96.0 / 72.0).round().clamp(2.0, 12.0) as u32
}

/// The polylines of a series in pixels: broken at points the axes cannot
/// show (NaN, Inf, ≤ 0 on a log axis).
fn pixel_runs(s: &super::Series, xm: &AxisMap, ym: &AxisMap) -> Vec<Vec<(f64, f64)>> {
    let points: Vec<(f64, f64)> = match s.kind {
        SeriesKind::Stairs => {
            let mut p = Vec::with_capacity(2 * s.x.len());
            for k in 0..s.x.len() {
                if k > 0 {
                    p.push((s.x[k], s.y[k - 1]));
                }
                p.push((s.x[k], s.y[k]));
            }
            p
        }
        _ => s.x.iter().copied().zip(s.y.iter().copied()).collect(),
    };
    let mut runs = Vec::new();
    let mut run: Vec<(f64, f64)> = Vec::new();
    for (x, y) in points {
        let p = (xm.px(x), ym.px(y));
        if p.0.is_finite() && p.1.is_finite() && p.0.abs() < 1e7 && p.1.abs() < 1e7 {
            run.push(p);
        } else if !run.is_empty() {
            runs.push(std::mem::take(&mut run));
        }
    }
    if !run.is_empty() {
        runs.push(run);
    }
    runs
}

/// Liang–Barsky clipping of a segment to the box.
fn clip(a: (f64, f64), b: (f64, f64), r: Rect) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let mut t0 = 0.0f64;
    let mut t1 = 1.0f64;
    for (p, q) in [
        (-dx, a.0 - r.x0),
        (dx, r.x1 - a.0),
        (-dy, a.1 - r.y0),
        (dy, r.y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
            if t0 > t1 {
                return None;
            }
        }
    }
    Some((
        (a.0 + t0 * dx, a.1 + t0 * dy),
        (a.0 + t1 * dx, a.1 + t1 * dy),
    ))
}

/// Split a polyline into dashes: `pattern` alternates on and off lengths.
fn dashes(run: &[(f64, f64)], pattern: &[f64]) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    let mut current: Vec<(f64, f64)> = Vec::new();
    let mut phase = 0usize;
    let mut left = pattern[0];
    for w in run.windows(2) {
        let (mut a, b) = (w[0], w[1]);
        let mut len = ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt();
        while len > 0.0 {
            let step = left.min(len);
            let f = step / len;
            let next = (a.0 + (b.0 - a.0) * f, a.1 + (b.1 - a.1) * f);
            if phase.is_multiple_of(2) {
                if current.is_empty() {
                    current.push(a);
                }
                current.push(next);
            }
            a = next;
            len -= step;
            left -= step;
            if left <= 1e-9 {
                if phase.is_multiple_of(2) && current.len() > 1 {
                    out.push(std::mem::take(&mut current));
                }
                current.clear();
                phase = (phase + 1) % pattern.len();
                left = pattern[phase];
            }
        }
    }
    if current.len() > 1 {
        out.push(current);
    }
    out
}

/// On and off lengths (pixels) of a line style at stroke width `w`.
fn dash_pattern(line: LineKind, w: f64) -> Vec<f64> {
    let w = w.max(1.5);
    match line {
        LineKind::Dashed => vec![6.0 * w, 4.0 * w],
        LineKind::Dotted => vec![w, 2.5 * w],
        LineKind::DashDot => vec![6.0 * w, 3.0 * w, w, 3.0 * w],
        LineKind::Solid | LineKind::None => Vec::new(),
    }
}

fn draw_series<DB: DrawingBackend>(
    root: &Area<DB>,
    s: &super::Series,
    xm: &AxisMap,
    ym: &AxisMap,
    plot: Rect,
) -> Result<(), PlotError> {
    let color = rgb(s.color);
    let width = stroke(s.style.width);
    let style: ShapeStyle = color.stroke_width(width);
    let runs = pixel_runs(s, xm, ym);
    if s.kind == SeriesKind::Stem {
        let base = if ym.scale == Scale::Log { ym.lo } else { 0.0 };
        for run in &runs {
            for &(px, py) in run {
                if let Some((a, b)) = clip((px, ym.px(base)), (px, py), plot) {
                    root.draw(&PathElement::new(vec![to_px(a), to_px(b)], style))
                        .map_err(render_error)?;
                }
            }
        }
    } else if s.style.line != LineKind::None {
        let w = width as f64;
        let pattern = dash_pattern(s.style.line, w);
        for run in &runs {
            // Clip each segment, joining consecutive visible pieces.
            let mut pieces: Vec<Vec<(f64, f64)>> = Vec::new();
            let mut open = false;
            for seg in run.windows(2) {
                match clip(seg[0], seg[1], plot) {
                    Some((a, b)) => {
                        if !open || pieces.is_empty() {
                            pieces.push(vec![a]);
                        }
                        if let Some(last) = pieces.last_mut() {
                            last.push(b);
                        }
                        open = b == seg[1];
                    }
                    None => open = false,
                }
            }
            for piece in pieces {
                let parts = if pattern.is_empty() {
                    vec![piece]
                } else {
                    dashes(&piece, &pattern)
                };
                for part in parts {
                    let px: Vec<(i32, i32)> = part.into_iter().map(to_px).collect();
                    root.draw(&PathElement::new(px, style))
                        .map_err(render_error)?;
                }
            }
        }
    }
    let marker = match (s.kind, s.style.marker) {
        (SeriesKind::Stem, Marker::None) => Marker::Circle,
        (_, m) => m,
    };
    if marker != Marker::None {
        let size = (s.style.marker_size * 96.0 / 72.0 / 2.0).clamp(1.5, 40.0);
        for run in &runs {
            for &p in run {
                if plot.contains(p) {
                    draw_marker(root, marker, p, size, color)?;
                }
            }
        }
    }
    Ok(())
}

fn draw_marker<DB: DrawingBackend>(
    root: &Area<DB>,
    marker: Marker,
    (x, y): (f64, f64),
    r: f64,
    color: RGBColor,
) -> Result<(), PlotError> {
    let e = render_error;
    let pt = |dx: f64, dy: f64| to_px((x + dx, y + dy));
    let polygon = |corners: &[(f64, f64)]| {
        let mut path: Vec<(i32, i32)> = corners.iter().map(|&(dx, dy)| pt(dx, dy)).collect();
        if let Some(&first) = path.first() {
            path.push(first);
        }
        root.draw(&PathElement::new(path, color.stroke_width(2)))
            .map_err(e)
    };
    let star = |points: usize, inner: f64| {
        let corners: Vec<(f64, f64)> = (0..2 * points)
            .map(|k| {
                let a =
                    std::f64::consts::PI * k as f64 / points as f64 - std::f64::consts::FRAC_PI_2;
                let rr = if k % 2 == 0 { r * 1.2 } else { r * 1.2 * inner };
                (rr * a.cos(), rr * a.sin())
            })
            .collect();
        polygon(&corners)
    };
    match marker {
        Marker::None => Ok(()),
        Marker::Circle => root
            .draw(&Circle::new(
                pt(0.0, 0.0),
                r.round() as u32,
                color.stroke_width(2),
            ))
            .map_err(e),
        Marker::Point => root
            .draw(&Circle::new(
                pt(0.0, 0.0),
                (r / 2.0).round().max(2.0) as u32,
                color.filled(),
            ))
            .map_err(e),
        Marker::Plus | Marker::Cross | Marker::Asterisk => {
            let mut arms = Vec::new();
            if marker != Marker::Cross {
                arms.push(((-r, 0.0), (r, 0.0)));
                arms.push(((0.0, -r), (0.0, r)));
            }
            if marker != Marker::Plus {
                let d = r * std::f64::consts::FRAC_1_SQRT_2;
                arms.push(((-d, -d), (d, d)));
                arms.push(((-d, d), (d, -d)));
            }
            for (a, b) in arms {
                root.draw(&PathElement::new(
                    vec![pt(a.0, a.1), pt(b.0, b.1)],
                    color.stroke_width(2),
                ))
                .map_err(e)?;
            }
            Ok(())
        }
        Marker::Square => polygon(&[(-r, -r), (r, -r), (r, r), (-r, r)]),
        Marker::Diamond => polygon(&[
            (0.0, -1.3 * r),
            (1.3 * r, 0.0),
            (0.0, 1.3 * r),
            (-1.3 * r, 0.0),
        ]),
        Marker::TriangleUp => polygon(&[(0.0, -1.2 * r), (1.1 * r, 0.8 * r), (-1.1 * r, 0.8 * r)]),
        Marker::TriangleDown => {
            polygon(&[(0.0, 1.2 * r), (1.1 * r, -0.8 * r), (-1.1 * r, -0.8 * r)])
        }
        Marker::TriangleRight => {
            polygon(&[(1.2 * r, 0.0), (-0.8 * r, 1.1 * r), (-0.8 * r, -1.1 * r)])
        }
        Marker::TriangleLeft => {
            polygon(&[(-1.2 * r, 0.0), (0.8 * r, 1.1 * r), (0.8 * r, -1.1 * r)])
        }
        Marker::Pentagram => star(5, 0.45),
        Marker::Hexagram => star(6, 0.6),
    }
}

/// A legend's place and text.
struct LegendLayout {
    rect: Rect,
    /// (label as drawn, series index).
    entries: Vec<(String, usize)>,
}

const LEGEND_ROW: f64 = 20.0;

/// Where the legend goes: the given corner, or for `Best` the corner whose
/// box covers the fewest drawn points (ties: NE, NW, SE, SW, as MATLAB
/// prefers the upper right). When every corner would hide data and the y
/// range is automatic, the range grows upwards to make room above the
/// data, so the legend hides nothing.
fn legend_layout<DB: DrawingBackend>(
    ax: &Axes,
    root: &Area<DB>,
    plot: Rect,
    xm: &AxisMap,
    ym: &mut AxisMap,
) -> Option<LegendLayout> {
    let entries: Vec<(String, usize)> = ax
        .legend_entries()
        .into_iter()
        .map(|(l, k)| (tex::label(&l), k))
        .collect();
    if entries.is_empty() {
        return None;
    }
    let text_font = font(13);
    let text_w = entries
        .iter()
        .map(|(l, _)| {
            root.estimate_text_size(l, &text_font)
                .map(|(w, _)| w)
                .unwrap_or(8 * l.len() as u32)
        })
        .max()
        .unwrap_or(0) as f64;
    let (bw, bh) = (text_w + 52.0, LEGEND_ROW * entries.len() as f64 + 8.0);
    let pad = 8.0;
    let corner = |loc: LegendLocation| -> Rect {
        let (x0, y0) = match loc {
            LegendLocation::NorthWest => (plot.x0 + pad, plot.y0 + pad),
            LegendLocation::SouthEast => (plot.x1 - pad - bw, plot.y1 - pad - bh),
            LegendLocation::SouthWest => (plot.x0 + pad, plot.y1 - pad - bh),
            _ => (plot.x1 - pad - bw, plot.y0 + pad),
        };
        Rect {
            x0,
            x1: x0 + bw,
            y0,
            y1: y0 + bh,
        }
    };
    let hidden = |r: Rect, ym: &AxisMap| {
        ax.series
            .iter()
            .flat_map(|s| pixel_runs(s, xm, ym).into_iter().flatten())
            .filter(|p| r.contains(*p))
            .count()
            + crossings(ax, xm, ym, r)
    };
    let location = match ax.legend.as_ref().map(|l| l.location) {
        Some(LegendLocation::Best) | None => {
            let candidates = [
                LegendLocation::NorthEast,
                LegendLocation::NorthWest,
                LegendLocation::SouthEast,
                LegendLocation::SouthWest,
            ];
            let best = candidates
                .into_iter()
                .min_by_key(|&loc| hidden(corner(loc), ym))
                .unwrap_or(LegendLocation::NorthEast);
            if hidden(corner(best), ym) > 0 && ax.ylim == Limits::Auto {
                make_room_above(ax, ym, (pad + bh + 6.0) / (plot.y1 - plot.y0));
                LegendLocation::NorthEast
            } else {
                best
            }
        }
        Some(loc) => loc,
    };
    Some(LegendLayout {
        rect: corner(location),
        entries,
    })
}

/// Raise the top of the y range so that the top `fraction` of the box is
/// free of data (in the axis's own scale, linear or log).
fn make_room_above(ax: &Axes, ym: &mut AxisMap, fraction: f64) {
    if !(0.0..0.6).contains(&fraction) {
        return;
    }
    let Some((_, top)) = range::finite_bounds(ax.series.iter().flat_map(|s| s.y.iter()), ym.scale)
    else {
        return;
    };
    let (lo, top) = (ym.t(ym.lo), ym.t(top));
    let hi = (top - fraction * lo) / (1.0 - fraction);
    if hi.is_finite() && hi > ym.t(ym.hi) {
        ym.hi = match ym.scale {
            Scale::Linear => hi,
            Scale::Log => 10f64.powf(hi),
        };
    }
}

fn draw_legend<DB: DrawingBackend>(
    ax: &Axes,
    root: &Area<DB>,
    layout: &LegendLayout,
) -> Result<(), PlotError> {
    let r = layout.rect;
    let e = render_error;
    root.draw(&Rectangle::new(
        [to_px((r.x0, r.y0)), to_px((r.x1, r.y1))],
        WHITE.mix(0.92).filled(),
    ))
    .map_err(e)?;
    root.draw(&Rectangle::new(
        [to_px((r.x0, r.y0)), to_px((r.x1, r.y1))],
        RGBColor(160, 160, 160).stroke_width(1),
    ))
    .map_err(e)?;
    let text_font = font(13);
    for (k, (label, idx)) in layout.entries.iter().enumerate() {
        let Some(s) = ax.series.get(*idx) else {
            continue;
        };
        let y = r.y0 + 4.0 + LEGEND_ROW * (k as f64 + 0.5);
        let (a, b) = ((r.x0 + 8.0, y), (r.x0 + 38.0, y));
        if s.style.line != LineKind::None || s.kind == SeriesKind::Stem {
            // The sample shows the line's own dashes.
            let width = stroke(s.style.width);
            let pattern = dash_pattern(s.style.line, f64::from(width));
            let parts = if pattern.is_empty() || s.kind == SeriesKind::Stem {
                vec![vec![a, b]]
            } else {
                dashes(&[a, b], &pattern)
            };
            for part in parts {
                let px: Vec<(i32, i32)> = part.into_iter().map(to_px).collect();
                root.draw(&PathElement::new(px, rgb(s.color).stroke_width(width)))
                    .map_err(e)?;
            }
        }
        if s.style.marker != Marker::None {
            let size = (s.style.marker_size * 96.0 / 72.0 / 2.0).clamp(1.5, 8.0);
            draw_marker(
                root,
                s.style.marker,
                ((a.0 + b.0) / 2.0, y),
                size,
                rgb(s.color),
            )?;
        }
        let style = text_font.pos(Pos::new(HPos::Left, VPos::Center));
        root.draw_text(label, &style, to_px((r.x0 + 44.0, y)))
            .map_err(e)?;
    }
    Ok(())
}

/// How many line segments pass through `r` (a dense line hidden under a
/// legend counts even where no sample point falls inside).
fn crossings(ax: &Axes, xm: &AxisMap, ym: &AxisMap, r: Rect) -> usize {
    ax.series
        .iter()
        .filter(|s| s.style.line != LineKind::None)
        .flat_map(|s| pixel_runs(s, xm, ym))
        .map(|run| {
            run.windows(2)
                .filter(|w| clip(w[0], w[1], r).is_some())
                .count()
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clipping_keeps_the_inside() {
        let r = Rect {
            x0: 0.0,
            x1: 10.0,
            y0: 0.0,
            y1: 10.0,
        };
        assert_eq!(
            clip((-5.0, 5.0), (15.0, 5.0), r),
            Some(((0.0, 5.0), (10.0, 5.0)))
        );
        assert_eq!(clip((-5.0, -5.0), (-1.0, 20.0), r), None);
        assert_eq!(
            clip((2.0, 2.0), (3.0, 3.0), r),
            Some(((2.0, 2.0), (3.0, 3.0)))
        );
    }

    #[test]
    fn dashes_follow_the_pattern() {
        let d = dashes(&[(0.0, 0.0), (20.0, 0.0)], &[4.0, 2.0]);
        // 0–4, 6–10, 12–16, 18–20.
        assert_eq!(d.len(), 4);
        assert_eq!(d[1], vec![(6.0, 0.0), (10.0, 0.0)]);
        assert_eq!(d[3], vec![(18.0, 0.0), (20.0, 0.0)]);
    }

    #[test]
    fn log_maps_and_nonpositive_breaks() {
        let m = AxisMap {
            lo: 1.0,
            hi: 100.0,
            scale: Scale::Log,
            p0: 0.0,
            p1: 200.0,
        };
        assert!((m.px(10.0) - 100.0).abs() < 1e-9);
        assert!(m.px(0.0).is_nan());
    }
}
