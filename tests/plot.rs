//! The plotting layer end to end: the figure model MATLAB's commands build
//! (read back from `interp.ctx.figures`), every bad input as a clear error,
//! figure files (PNG header parsed by hand, SVG text), rendering of hostile
//! data, and the braille sketch.
//!
//! Expected values come from MATLAB's documentation (the `plot` argument
//! rules, `ColorOrder`, line-spec colours, `subplot` numbering, `axis`
//! returning `[xmin xmax ymin ymax]`), from GNU Octave's own plotting code
//! (`__plt2vm__` pairs a vector `x` with the rows of `Y` first, then its
//! columns; the Octave here has no graphics toolkit, so it cannot draw) or
//! are derived by hand where noted.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

use odelab::lang::Interp;
use odelab::plot::{
    braille, render, Axes, Color, Figure, Figures, LegendLocation, Limits, LineKind, Marker, Scale,
    SeriesKind, Style,
};
use odelab::session::{eval_to_string, run_and_render, SharedBuffer, STACK_BYTES};

// ---------------------------------------------------------------- helpers

/// What a script left behind: its figures, its output, its rendered
/// error, and how many warnings it raised.
struct Run {
    figures: Figures,
    out: String,
    err: Option<String>,
    warnings: u64,
}

fn run(src: &str) -> Run {
    let src = src.to_string();
    std::thread::Builder::new()
        .stack_size(STACK_BYTES)
        .spawn(move || {
            let buf = SharedBuffer::default();
            let mut interp = Interp::new(Box::new(buf.clone()));
            let err = run_and_render(&mut interp, &src, "<input>").err();
            Run {
                figures: interp.ctx.figures.clone(),
                out: buf.text(),
                err,
                warnings: interp.ctx.warnings_raised,
            }
        })
        .expect("a thread starts")
        .join()
        .expect("the interpreter does not panic")
}

/// Run `src`, which must succeed, and return its figures.
fn figs(src: &str) -> Figures {
    let r = run(src);
    assert_eq!(r.err, None, "unexpected error for {src:?}");
    r.figures
}

/// The only axes of the only figure.
fn only_axes(f: &Figures) -> &Axes {
    assert_eq!(f.open().len(), 1, "one figure");
    let fig = &f.open()[0];
    assert_eq!(fig.axes.len(), 1, "one axes");
    &fig.axes[0]
}

/// `src` fails with a rendered error containing `message`, a caret line,
/// and no internal error.
fn fails(src: &str, message: &str) -> String {
    let (_, err) = eval_to_string(src);
    let err = err.unwrap_or_else(|| panic!("expected an error for {src:?}"));
    assert!(
        err.contains(message),
        "error for {src:?} was {err:?}, wanted {message:?}"
    );
    assert!(err.starts_with("error: "), "{err}");
    assert!(err.contains('^'), "the error has a caret: {err}");
    assert!(!err.contains("internal error"), "{err}");
    err
}

/// MATLAB's colour from its documented 0..1 triple.
fn unit(r: f64, g: f64, b: f64) -> Color {
    let c = |v: f64| (v * 255.0).round() as u8;
    Color(c(r), c(g), c(b))
}

/// MATLAB's default `ColorOrder` (R2014b+), as its documentation lists it
/// (0.3010 is MATLAB's fifth blue component, not log10(2)).
#[allow(clippy::approx_constant)]
fn matlab_order() -> [Color; 7] {
    [
        unit(0.0, 0.4470, 0.7410),
        unit(0.8500, 0.3250, 0.0980),
        unit(0.9290, 0.6940, 0.1250),
        unit(0.4940, 0.1840, 0.5560),
        unit(0.4660, 0.6740, 0.1880),
        unit(0.3010, 0.7450, 0.9330),
        unit(0.6350, 0.0780, 0.1840),
    ]
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

/// A fresh, empty directory under the system's temp dir.
struct TempDir(PathBuf);

impl TempDir {
    fn new(tag: &str) -> TempDir {
        static N: AtomicUsize = AtomicUsize::new(0);
        let n = N.fetch_add(1, Ordering::SeqCst);
        let dir =
            std::env::temp_dir().join(format!("odelab-plot-test-{}-{tag}-{n}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("a temp dir");
        TempDir(dir)
    }

    fn path(&self, name: &str) -> PathBuf {
        self.0.join(name)
    }

    /// The path as a MATLAB string literal.
    fn lit(&self, name: &str) -> String {
        format!(
            "'{}'",
            self.path(name).display().to_string().replace('\'', "''")
        )
    }

    fn names(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(&self.0)
            .expect("readable")
            .filter_map(|e| e.ok())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    fn no_temporaries(&self) {
        let names = self.names();
        assert!(
            !names.iter().any(|n| n.contains(".tmp")),
            "temporary files left: {names:?}"
        );
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// Width and height from a PNG's IHDR chunk, read by hand.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert!(bytes.len() > 33, "a PNG has at least a signature and IHDR");
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "PNG signature");
    assert_eq!(&bytes[8..12], &[0, 0, 0, 13], "IHDR is 13 bytes long");
    assert_eq!(&bytes[12..16], b"IHDR", "the first chunk is IHDR");
    let be = |b: &[u8]| u32::from_be_bytes([b[0], b[1], b[2], b[3]]);
    assert_eq!(&bytes[bytes.len() - 8..bytes.len() - 4], b"IEND");
    (be(&bytes[16..20]), be(&bytes[20..24]))
}

fn svg_ok(svg: &str) {
    let t = svg.trim();
    assert!(
        t.starts_with("<svg"),
        "starts with <svg: {}",
        &t[..t.len().min(80)]
    );
    assert!(t.ends_with("</svg>"), "ends with </svg>");
    assert_eq!(
        t.matches("<svg").count(),
        t.matches("</svg>").count(),
        "balanced svg elements"
    );
    assert!(!t.contains("NaN"), "no NaN coordinates in the SVG");
    assert!(!t.contains("inf"), "no infinite coordinates in the SVG");
}

/// Whether a `<text>` element of the SVG reads exactly `s` (plotters
/// writes the text on a line of its own).
fn svg_has_text(svg: &str, s: &str) -> bool {
    svg.contains(&format!(">\n{s}\n</text>"))
}

/// A figure built directly on the model: one axes, the given series.
fn model(series: &[(Vec<f64>, Vec<f64>)], xscale: Scale, yscale: Scale) -> Figure {
    let mut f = Figures::default();
    let ax = f.current_axes();
    ax.prepare(xscale, yscale);
    for (x, y) in series {
        ax.add(
            x.clone(),
            y.clone(),
            Style::default(),
            SeriesKind::Line,
            None,
        );
    }
    f.open()[0].clone()
}

/// Both renderings succeed and look like files; the PNG is `size`.
fn renders(fig: &Figure, size: (u32, u32)) {
    let svg = render::svg(fig).expect("SVG renders");
    svg_ok(&svg);
    let png = render::png(fig).expect("PNG renders");
    assert_eq!(png_size(&png), size);
    let _ = braille::render(fig, false);
    let _ = braille::render(fig, true);
}

// ---------------------------------------------------- the figure model

#[test]
fn plot_of_a_matrix_is_one_line_per_column_in_the_colour_order() {
    // x has 4 elements and Y is 4×3: Y's rows match x, so each of its
    // three columns is a line (MATLAB's plot doc; Octave's __plt2vm__).
    let f = figs("x = (1:4)'; Y = [x, 2*x, 3*x]; plot(x, Y)");
    let ax = only_axes(&f);
    assert_eq!(ax.series.len(), 3);
    let order = matlab_order();
    for (k, s) in ax.series.iter().enumerate() {
        assert_eq!(s.x, vec![1.0, 2.0, 3.0, 4.0]);
        let m = (k + 1) as f64;
        assert_eq!(s.y, vec![m, 2.0 * m, 3.0 * m, 4.0 * m], "column {k}");
        assert_eq!(s.color, order[k], "colour of line {k}");
        assert_eq!(s.kind, SeriesKind::Line);
        assert_eq!(s.style.line, LineKind::Solid);
        assert_eq!(s.style.marker, Marker::None);
        // MATLAB's defaults: LineWidth 0.5, MarkerSize 6.
        assert_eq!(s.style.width, 0.5);
        assert_eq!(s.style.marker_size, 6.0);
    }
    assert_eq!(ax.xscale, Scale::Linear);
    assert_eq!(ax.yscale, Scale::Linear);
}

#[test]
fn a_vector_x_pairs_with_rows_when_the_columns_do_not_match() {
    // Y is 2×4 and x has 4: Y's rows do not match, its columns do, so
    // each row is a line.
    let f = figs("x = 1:4; plot(x, [x; x.^2])");
    let ax = only_axes(&f);
    assert_eq!(ax.series.len(), 2);
    assert_eq!(ax.series[1].y, vec![1.0, 4.0, 9.0, 16.0]);
    // A square Y pairs with columns (rows are tried first).
    let f = figs("plot(1:3, [1 2 3; 4 5 6; 7 8 9])");
    let ax = only_axes(&f);
    assert_eq!(ax.series[0].y, vec![1.0, 4.0, 7.0]);
    // A matrix x with a vector y: each column of x against y.
    let f = figs("plot([1 2; 3 4; 5 6], [0 1 2])");
    let ax = only_axes(&f);
    assert_eq!(ax.series.len(), 2);
    assert_eq!(ax.series[1].x, vec![2.0, 4.0, 6.0]);
    assert_eq!(ax.series[1].y, vec![0.0, 1.0, 2.0]);
    // Two matrices of one size: column against column.
    let f = figs("plot([1 2; 3 4], [5 6; 7 8])");
    let ax = only_axes(&f);
    assert_eq!(ax.series[0].x, vec![1.0, 3.0]);
    assert_eq!(ax.series[1].y, vec![6.0, 8.0]);
}

#[test]
fn plot_of_y_alone_uses_the_index_and_complex_data_real_vs_imaginary() {
    let f = figs("plot([3 1 2])");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.x, vec![1.0, 2.0, 3.0]);
    assert_eq!(s.y, vec![3.0, 1.0, 2.0]);
    // A matrix alone: each column against its row numbers.
    let f = figs("plot([1 2; 3 4; 5 6])");
    let ax = only_axes(&f);
    assert_eq!(ax.series.len(), 2);
    assert_eq!(ax.series[1].x, vec![1.0, 2.0, 3.0]);
    assert_eq!(ax.series[1].y, vec![2.0, 4.0, 6.0]);
    // plot(z) of complex z: imag(z) against real(z).
    let f = figs("plot([1+2i, 3-1i])");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.x, vec![1.0, 3.0]);
    assert_eq!(s.y, vec![2.0, -1.0]);
}

#[test]
fn line_specs_and_properties() {
    let f = figs("plot(1:3, [1 4 9], 'r*-', 1:3, [1 2 3], 'bd:', 1:3, [3 2 1], '--o')");
    let ax = only_axes(&f);
    let s = &ax.series;
    // MATLAB's doc: 'r' is [1 0 0], 'b' is [0 0 1].
    assert_eq!(s[0].color, Color(255, 0, 0));
    assert_eq!(
        (s[0].style.marker, s[0].style.line),
        (Marker::Asterisk, LineKind::Solid)
    );
    assert_eq!(s[1].color, Color(0, 0, 255));
    assert_eq!(
        (s[1].style.marker, s[1].style.line),
        (Marker::Diamond, LineKind::Dotted)
    );
    // No colour given: the first colour of the order (the explicit ones
    // before it do not use up the order).
    assert_eq!(s[2].color, matlab_order()[0]);
    assert_eq!(
        (s[2].style.marker, s[2].style.line),
        (Marker::Circle, LineKind::Dashed)
    );

    let f = figs(
        "plot(0:2, [0 1 0], 'LineWidth', 2, 'MarkerSize', 10, 'Color', [0 0.5 1], \
         'LineStyle', '-.', 'Marker', 'square', 'DisplayName', 'v(t)')",
    );
    let s = &only_axes(&f).series[0];
    assert_eq!(s.style.width, 2.0);
    assert_eq!(s.style.marker_size, 10.0);
    assert_eq!(s.color, unit(0.0, 0.5, 1.0));
    assert_eq!(s.style.line, LineKind::DashDot);
    assert_eq!(s.style.marker, Marker::Square);
    assert_eq!(s.label.as_deref(), Some("v(t)"));
    // Property names are case-insensitive; colours by name.
    let f = figs("plot(1:2, 'color', 'black', 'linewidth', 3)");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.color, Color(0, 0, 0));
    assert_eq!(s.style.width, 3.0);
    // A marker alone draws no line (MATLAB: 'o' is markers only).
    let f = figs("plot(1:3, 'o')");
    assert_eq!(only_axes(&f).series[0].style.line, LineKind::None);
}

#[test]
fn line_spec_colours_are_matlabs() {
    // MATLAB's LineSpec table: g [0 1 0], c [0 1 1], m [1 0 1], y [1 1 0],
    // k [0 0 0], w [1 1 1].
    let f = figs(
        "hold on; plot(1:2, 'g'); plot(1:2, 'c'); plot(1:2, 'm'); plot(1:2, 'y'); \
         plot(1:2, 'k'); plot(1:2, 'w')",
    );
    let colours: Vec<Color> = only_axes(&f).series.iter().map(|s| s.color).collect();
    assert_eq!(
        colours,
        vec![
            Color(0, 255, 0),
            Color(0, 255, 255),
            Color(255, 0, 255),
            Color(255, 255, 0),
            Color(0, 0, 0),
            Color(255, 255, 255)
        ]
    );
}

#[test]
fn hold_keeps_and_a_new_plot_replaces() {
    let f = figs("plot(1:3); hold on; plot(3:-1:1); plot([2 2 2])");
    let ax = only_axes(&f);
    assert_eq!(ax.series.len(), 3);
    assert!(ax.hold);
    // The colour order goes on under hold.
    let order = matlab_order();
    let colours: Vec<Color> = ax.series.iter().map(|s| s.color).collect();
    assert_eq!(colours, order[..3].to_vec());

    // Without hold a new plot replaces the series and the labels, and the
    // colour order starts again.
    let f = figs("plot(1:3); title('first'); xlabel('t'); hold off; plot([5 6])");
    let ax = only_axes(&f);
    assert_eq!(ax.series.len(), 1);
    assert_eq!(ax.series[0].y, vec![5.0, 6.0]);
    assert_eq!(ax.series[0].color, order[0]);
    assert_eq!(ax.title, None);
    assert_eq!(ax.xlabel, None);

    // hold with no argument toggles; `hold all` is `hold on`.
    let f = figs("hold; plot(1:2); plot(2:3)");
    assert_eq!(only_axes(&f).series.len(), 2);
    let f = figs("hold on; hold; plot(1:2); plot(2:3)");
    assert_eq!(only_axes(&f).series.len(), 1);
    let f = figs("hold all; plot(1:2); plot(2:3)");
    assert_eq!(only_axes(&f).series.len(), 2);

    // Under hold the labels stay too.
    let f = figs("plot(1:3); title('a'); hold on; plot(2:4)");
    assert_eq!(only_axes(&f).title.as_deref(), Some("a"));

    // line() adds to the axes even without hold.
    let f = figs("plot(1:2); line([0 1], [1 0])");
    assert_eq!(only_axes(&f).series.len(), 2);
}

#[test]
fn colour_order_wraps_after_seven() {
    let f = figs("plot(1:2, repmat((1:8)', 1, 2))");
    let ax = only_axes(&f);
    // x has 2 elements and Y is 8×2: Y's 8 rows do not match x, its 2
    // columns do, so each row is a line: 8 lines of 2 points, the eighth
    // taking the colour order's first colour again.
    assert_eq!(ax.series.len(), 8);
    assert_eq!(ax.series[7].y, vec![8.0, 8.0]);
    assert_eq!(ax.series[7].color, matlab_order()[0]);
    assert_eq!(ax.series[6].color, matlab_order()[6]);
}

#[test]
fn subplot_cells_and_figures() {
    let f =
        figs("subplot(2,3,5); plot(1:2); subplot(2,3,1); plot(3:4); subplot(2,3,5); title('five')");
    let fig = &f.open()[0];
    assert_eq!(fig.axes.len(), 2);
    let five = fig
        .axes
        .iter()
        .find(|a| a.cells == (5, 5))
        .expect("panel 5");
    assert_eq!(five.grid, (2, 3));
    assert_eq!(
        five.title.as_deref(),
        Some("five"),
        "subplot(2,3,5) again selects it"
    );
    assert_eq!(five.series[0].y, vec![1.0, 2.0]);
    // subplot(mnp) is the same as subplot(m, n, p).
    let f = figs("subplot(212); plot(1:2)");
    let ax = only_axes(&f);
    assert_eq!((ax.grid, ax.cells), ((2, 1), (2, 2)));
    // A vector p spans cells.
    let f = figs("subplot(2,2,[1 2]); plot(1:2)");
    assert_eq!(only_axes(&f).cells, (1, 2));
    // A panel of another grid that overlaps deletes the old one (MATLAB).
    let f = figs("subplot(2,2,1); plot(1:2); subplot(2,2,2); plot(1:2); subplot(1,1,1); plot(1:3)");
    let ax = only_axes(&f);
    assert_eq!(ax.series[0].x.len(), 3);

    // figure numbers: figure(3), then figure gives 4; close removes one.
    let f = figs("figure(3); plot(1:2); figure; plot(1:3); figure(3); title('three')");
    let numbers: Vec<u32> = f.open().iter().map(|g| g.number).collect();
    assert_eq!(numbers, vec![3, 4]);
    assert_eq!(
        f.get(3).map(|g| g.axes[0].title.clone()),
        Some(Some("three".into()))
    );
    let r = run("figure(2); h = gcf");
    assert_eq!(r.out, "h = 2\n");
    let r = run("h1 = figure, h2 = figure, close, h3 = gcf");
    assert_eq!(
        r.out, "h1 = 1\nh2 = 2\nh3 = 1\n",
        "close closes the current one"
    );
    let f = figs("figure(1); figure(2); close(1)");
    assert_eq!(f.open().len(), 1);
    assert_eq!(f.open()[0].number, 2);
    let f = figs("figure(1); figure(2); close all");
    assert!(f.open().is_empty());
    // clf empties the current figure.
    let f = figs("plot(1:3); sgtitle('all'); clf");
    assert!(f.open()[0].axes.is_empty());
    assert_eq!(f.open()[0].title, None);
    let f = figs("subplot(2,1,1); sgtitle('Responses')");
    assert_eq!(f.open()[0].title.as_deref(), Some("Responses"));
}

#[test]
fn log_variants_set_the_scales() {
    let ax = |src: &str| {
        let f = figs(src);
        let a = only_axes(&f);
        (a.xscale, a.yscale)
    };
    assert_eq!(ax("semilogy(1:3, [1 10 100])"), (Scale::Linear, Scale::Log));
    assert_eq!(ax("semilogx([1 10 100], 1:3)"), (Scale::Log, Scale::Linear));
    assert_eq!(
        ax("loglog([1 10 100], [1 10 100])"),
        (Scale::Log, Scale::Log)
    );
    // A plain plot afterwards (no hold) is linear again.
    assert_eq!(
        ax("loglog([1 10], [1 10]); plot(1:2)"),
        (Scale::Linear, Scale::Linear)
    );
    // Log limits run over whole decades: data 10..10^10 → [10 10^10];
    // data 2..300 → [1 1000] (hand: floor/ceil of log10).
    let r = run("semilogy(1:10, 10.^(1:10)); v = axis; fprintf('%g ', v(3:4))");
    assert_eq!(r.out.trim(), "10 1e+10");
    let r = run("loglog([2 300], [2 300]); v = axis; fprintf('%g ', v)");
    assert_eq!(r.out.trim(), "1 1000 1 1000");
}

#[test]
fn labels_legend_grid_text() {
    let f = figs(
        "plot(1:3); hold on; plot(3:-1:1); xlabel('\\theta (rad)'); ylabel('\\omega_n'); \
         title('Response'); grid on; legend('up', 'down', 'Location', 'southwest'); text(2, 2, 'here')",
    );
    let ax = only_axes(&f);
    assert_eq!(ax.xlabel.as_deref(), Some("\\theta (rad)"), "kept as typed");
    assert_eq!(ax.ylabel.as_deref(), Some("\\omega_n"));
    assert_eq!(ax.title.as_deref(), Some("Response"));
    assert!(ax.grid_lines);
    let legend = ax.legend.as_ref().expect("a legend");
    assert_eq!(legend.labels, vec!["up".to_string(), "down".to_string()]);
    assert_eq!(legend.location, LegendLocation::SouthWest);
    assert_eq!(
        ax.legend_entries(),
        vec![("up".to_string(), 0), ("down".to_string(), 1)]
    );
    assert_eq!(ax.texts, vec![(2.0, 2.0, "here".to_string())]);

    // legend({...}) and legend off; the default location is 'best'.
    let f = figs("plot(1:3); legend({'a'})");
    let l = only_axes(&f).legend.clone().expect("legend");
    assert_eq!(
        (l.labels, l.location),
        (vec!["a".to_string()], LegendLocation::Best)
    );
    let f = figs("plot(1:3); legend('a'); legend off");
    assert_eq!(only_axes(&f).legend, None);
    // legend alone: DisplayName, else data1, data2 (MATLAB's names).
    let f = figs("plot(1:3, 'DisplayName', 'x(t)'); hold on; plot(1:3); legend");
    let ax = only_axes(&f);
    assert_eq!(
        ax.legend_entries(),
        vec![("x(t)".to_string(), 0), ("data2".to_string(), 1)]
    );
    // grid off, grid toggles.
    let f = figs("plot(1:2); grid on; grid off");
    assert!(!only_axes(&f).grid_lines);
    let f = figs("plot(1:2); grid");
    assert!(only_axes(&f).grid_lines);
}

#[test]
fn legend_with_more_labels_than_lines_warns_and_keeps_the_first() {
    let r = run("plot(1:3); legend('a', 'b', 'c')");
    assert_eq!(r.err, None);
    assert_eq!(r.warnings, 1);
    let ax = only_axes(&r.figures);
    assert_eq!(
        ax.legend.as_ref().map(|l| l.labels.clone()),
        Some(vec!["a".to_string()])
    );
    // The warning reaches standard error, in MATLAB's words.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_odelab"))
        .args(["-e", "plot(1:3); legend('a', 'b')"])
        .output()
        .expect("odelab runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("warning: legend: Ignoring extra legend entries."),
        "{stderr}"
    );
    assert_eq!(out.status.code(), Some(0));
}

#[test]
fn axis_limits() {
    // axis tight: exactly the data range; v = axis is [xmin xmax ymin ymax].
    let r = run("plot([0.5 2.5], [-3 7]); axis tight; v = axis; fprintf('%g ', v)");
    assert_eq!(r.err, None);
    assert_eq!(r.out.trim(), "0.5 2.5 -3 7");
    let ax = only_axes(&r.figures);
    assert_eq!((ax.xlim, ax.ylim), (Limits::Tight, Limits::Tight));
    // Manual limits are what was given.
    let r = run("plot(1:10); axis([0 20 -1 1]); v = axis; fprintf('%g ', v)");
    assert_eq!(r.out.trim(), "0 20 -1 1");
    let ax = only_axes(&r.figures);
    assert_eq!(ax.xlim, Limits::Manual(0.0, 20.0));
    let r = run("plot(1:10); xlim([0 2]); ylim([-5 5]); a = xlim; b = ylim; fprintf('%g ', a, b)");
    assert_eq!(r.out.trim(), "0 2 -5 5");
    // Automatic limits widen to round ticks: data 0..1 and 0..100 are
    // already round (MATLAB shows [0 1] and [0 100]).
    let r = run("plot([0 1], [0 100]); fprintf('%g ', axis)");
    assert_eq!(r.out.trim(), "0 1 0 100");
    // A constant zero line: MATLAB centres it in [-1 1].
    let r = run("plot([0 1], [0 0]); v = axis; fprintf('%g ', v(3:4))");
    assert_eq!(r.out.trim(), "-1 1");
    // Data 0.13..0.87 widens to round ends enclosing it.
    let r = run("plot([0 1], [0.13 0.87]); v = axis; fprintf('%g ', v(3:4))");
    let v: Vec<f64> = r
        .out
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert!(
        v[0] <= 0.13 && v[0] >= 0.0 && v[1] >= 0.87 && v[1] <= 1.0,
        "{v:?}"
    );
    // axis equal sets the flag; axis auto and normal undo.
    let f = figs("plot(1:3); axis equal");
    assert!(only_axes(&f).equal);
    let f = figs("plot(1:3); axis tight; axis auto; axis normal");
    let ax = only_axes(&f);
    assert_eq!(
        (ax.xlim, ax.ylim, ax.equal),
        (Limits::Auto, Limits::Auto, false)
    );
    // Command syntax with two words.
    let f = figs("plot(1:3); axis tight equal");
    let ax = only_axes(&f);
    assert!(ax.equal && ax.xlim == Limits::Tight);
    // No data: [0 1 0 1] (MATLAB's empty axes).
    let r = run("v = axis; fprintf('%g ', v)");
    assert_eq!(r.out.trim(), "0 1 0 1");
}

#[test]
fn fplot_samples_the_expression_and_the_handle() {
    let f = figs("syms t; fplot(sin(t), [0 pi])");
    let s = &only_axes(&f).series[0];
    assert!(s.x.len() >= 50, "enough points for a smooth curve");
    assert_eq!(s.x[0], 0.0);
    assert!(close(*s.x.last().unwrap(), std::f64::consts::PI, 1e-12));
    for (x, y) in s.x.iter().zip(&s.y) {
        assert!(close(*y, x.sin(), 1e-12), "sin({x}) = {y}");
    }
    let f = figs("fplot(@(t) t.^2 - 1, [-1 2], 'r--')");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.x[0], -1.0);
    assert_eq!(*s.x.last().unwrap(), 2.0);
    assert!(s
        .x
        .iter()
        .zip(&s.y)
        .all(|(x, y)| close(*y, x * x - 1.0, 1e-12)));
    assert_eq!(s.color, Color(255, 0, 0));
    assert_eq!(s.style.line, LineKind::Dashed);
    // A handle that does not vectorise is called point by point.
    let f = figs("fplot(@(t) max(t, 0), [-1 1])");
    let s = &only_axes(&f).series[0];
    assert!(s
        .x
        .iter()
        .zip(&s.y)
        .all(|(x, y)| close(*y, x.max(0.0), 1e-12)));
    // MATLAB's default interval is [-5 5].
    let f = figs("syms x; fplot(x^3)");
    let s = &only_axes(&f).series[0];
    assert_eq!((s.x[0], *s.x.last().unwrap()), (-5.0, 5.0));
    assert!(close(s.y[0], -125.0, 1e-9));
    // A symbolic expression with constants only in it.
    let f = figs("syms t; fplot(exp(-t/2)*cos(4*t), [0 5])");
    let s = &only_axes(&f).series[0];
    assert!(s.x.iter().zip(&s.y).all(|(x, y)| close(
        *y,
        (-x / 2.0).exp() * (4.0 * x).cos(),
        1e-12
    )));
}

#[test]
fn stem_stairs_scatter() {
    let f = figs("stem([1 2 3], [4 5 6])");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.kind, SeriesKind::Stem);
    assert_eq!(s.y, vec![4.0, 5.0, 6.0]);
    // stem(y): against 1..n.
    let f = figs("stem([2 0 1])");
    assert_eq!(only_axes(&f).series[0].x, vec![1.0, 2.0, 3.0]);
    // stem's range always includes the zero its stems rise from: draws.
    let f = figs("stairs(0:3, [1 3 2 4])");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.kind, SeriesKind::Stairs);
    assert_eq!(s.x, vec![0.0, 1.0, 2.0, 3.0]);
    let f = figs("scatter([1 2 3], [3 1 2])");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.style.line, LineKind::None);
    assert_eq!(
        s.style.marker,
        Marker::Circle,
        "MATLAB's scatter marker is 'o'"
    );
    // scatter(x, y, sz, c) with a size and a colour letter.
    let f = figs("scatter([1 2 3], [3 1 2], 20, 'r')");
    let s = &only_axes(&f).series[0];
    assert_eq!(s.style.line, LineKind::None);
    // stem(..., 'filled') and scatter(..., 'filled') are MATLAB options.
    let f = figs("stem(1:3, [1 2 3], 'filled')");
    assert_eq!(only_axes(&f).series[0].kind, SeriesKind::Stem);
    let f = figs("scatter(1:3, [1 2 3], 'filled')");
    assert_eq!(only_axes(&f).series[0].style.line, LineKind::None);
}

#[test]
fn a_script_without_plots_opens_no_figure() {
    let f = figs("x = 1 + 1;");
    assert!(f.open().is_empty());
}

// ------------------------------------------------------------ bad input

#[test]
fn bad_line_specs_and_properties_are_clear_errors() {
    // 'q' is neither a spec nor a property: say which character is wrong.
    fails("plot(1:3, 'q')", "'q' is not part of a line spec");
    fails("plot(1:3, 1:3, 'r', 'bq')", "'q'");
    fails("plot(1:3, 'rb')", "colour twice");
    fails("plot(1:3, 'r--:')", "line style twice");
    fails("plot(1:3, [1 2])", "same length");
    fails("plot(1:3, [1 2; 3 4])", "must match");
    fails("plot([1 2; 3 4], [1 2 3; 4 5 6])", "same size");
    fails("plot(1:3, 1:3, 'Foo', 2)", "unknown property 'Foo'");
    fails("plot(1:3, 1:3, 'rq', 2)", "'q' is not part of a line spec");
    fails("plot(1:3, 1:3, 'r', 'b')", "must follow the data");
    fails("plot(1:3, 1:3, 'LineWidth')", "'LineWidth' has no value");
    fails(
        "plot(1:3, 'LineWidth', -1)",
        "LineWidth must be a positive number",
    );
    fails(
        "plot(1:3, 'LineWidth', NaN)",
        "LineWidth must be a positive number",
    );
    fails("plot(1:3, 'MarkerSize', 'big')", "MarkerSize");
    fails("plot(1:3, 'Color', 'purple')", "'purple' is not a colour");
    fails(
        "plot(1:3, 'Color', [2 0 0])",
        "three values between 0 and 1",
    );
    fails("plot(1:3, 'Color', [1 0])", "three values between 0 and 1");
    fails("plot(1:3, 'LineStyle', '~')", "LineStyle '~'");
    fails("plot(1:3, 'Marker', 'star')", "Marker 'star'");
    fails("plot('r')", "must follow the data");
    fails("plot({1, 2})", "numeric");
    fails("plot(1:3, 'abc')", "'a' is not part of a line spec");
    fails("syms t; plot(t, sin(t))", "symbolic");
    fails("plot(ones(2, 2, 2))", "3 dimensions");
    fails("plot(1:8, ones(2, 2, 2))", "3 dimensions");
    fails("s.a = 1; plot(s)", "numeric");
    fails("semilogy(1:3, 'q')", "semilogy");
    fails("stem(1:3, 'q')", "stem");
}

#[test]
fn bad_figure_commands_are_clear_errors() {
    fails("subplot(2,2,5)", "exceeds the number of panels");
    fails("subplot(0,1,1)", "rows");
    fails("subplot(1,0,1)", "columns");
    fails("subplot(2,2,0)", "panel");
    fails("subplot(2,2,1.5)", "whole number");
    fails("subplot(2,2,NaN)", "whole number");
    fails("subplot(1000,1000,1)", "at most");
    fails("subplot(1e300,1,1)", "rows");
    fails("subplot(2,2,[1 5])", "exceeds");
    fails("subplot(2,2)", "subplot(m, n, p)");
    fails("subplot(1234)", "subplot");
    fails("subplot(210)", "three digits");
    fails("subplot(101)", "three digits");
    fails("figure(-1)", "whole number");
    fails("figure(0)", "whole number");
    fails("figure(1.5)", "whole number");
    fails("figure(Inf)", "whole number");
    fails("figure(NaN)", "whole number");
    fails("close(1.5)", "whole number");
    fails("close foo", "close all");
    fails("hold maybe", "hold on");
    fails("grid sometimes", "grid on");
    fails("axis foo", "unknown option 'foo'");
    fails("axis([1 2 3])", "[x0 x1 y0 y1]");
    fails("axis([2 1 0 1])", "increasing");
    fails("xlim([2 1])", "increasing");
    fails("ylim([NaN 1])", "increasing");
    fails("xlim([1 2 3])", "[a b]");
    fails("xlim foo", "xlim");
    fails(
        "legend('Location', 'nowhere')",
        "unknown Location 'nowhere'",
    );
    fails("title('a', 'FontSize')", "pairs");
    fails("xlabel({1, {2}}, 1)", "pairs");
    fails("text(1, 2)", "Not enough input arguments");
    fails("text('a', 2, 'b')", "position as numbers");
}

#[test]
fn fplot_errors() {
    fails("syms x y; fplot(x*y, [0 1])", "one variable");
    fails("syms x; fplot(x, [1 0])", "a < b");
    fails("syms x; fplot(x, [0 Inf])", "finite");
    fails("syms x; fplot(x, [0 1 2])", "[a b]");
    fails(
        "fplot(3, [0 1])",
        "symbolic expression or a function handle",
    );
    fails("fplot('sin(x)', [0 1])", "function handle");
    // A handle that gives two values per point is not a curve.
    fails("fplot(@(t) [t t], [0 1])", "one value for each t");
    fails("fplot(@(t) undefined_thing(t), [0 1])", "undefined_thing");
    fails("syms x; fplot([x x^2], [0 1])", "one expression");
}

#[test]
fn bad_saving_is_a_clear_error() {
    let dir = TempDir::new("badsave");
    fails("plot(1:3); saveas(gcf, 'x.pdf')", "x.pdf");
    fails("plot(1:3); saveas(gcf, 'x', 'pdf')", "pdf");
    fails("plot(1:3); print", "file name");
    fails("plot(1:3); print('-dpng')", "file name");
    fails("plot(1:3); print -dpdf out", "pdf");
    fails("plot(1:3); print('noext')", ".png or .svg");
    fails("plot(1:3); saveas(7, 'a.png')", "no figure 7");
    fails("plot(1:3); saveas(1.5, 'a.png')", "whole number");
    fails("plot(1:3); saveas(gcf, '')", "file name");
    fails("plot(1:3); saveas(gcf, 3)", "file name must be a string");
    fails(
        "plot(1:3); exportgraphics(gcf, 'a.png', 'Resolution')",
        "pairs",
    );
    let missing = dir.lit("no/such/dir/f.png");
    let err = fails(
        &format!("plot(1:3); saveas(gcf, {missing})"),
        "cannot write",
    );
    assert!(
        err.contains("no/such/dir"),
        "the message names the path: {err}"
    );
    fails(
        &format!("plot(1:3); print('-dsvg', {})", dir.lit("nope/f")),
        "cannot write",
    );
    // A directory where the file should go: the rename fails.
    std::fs::create_dir(dir.path("taken.png")).expect("mkdir");
    fails(
        &format!("plot(1:3); saveas(gcf, {})", dir.lit("taken.png")),
        "cannot write",
    );
    dir.no_temporaries();
    assert_eq!(dir.names(), vec!["taken.png".to_string()]);
}

#[test]
fn nan_inf_and_empty_data_are_accepted() {
    // MATLAB draws what is finite and leaves gaps; empty data draws nothing.
    let f = figs("plot([1 NaN 3], [1 2 Inf]); plot([], []); hold on; plot(zeros(1, 0))");
    assert!(
        only_axes(&f).series.is_empty(),
        "plot([], []) replaced the line"
    );
    let f = figs("plot([NaN NaN], [NaN NaN]); v = axis;");
    let fig = &f.open()[0];
    renders(fig, (800, 600));
    let r = run("plot([1 NaN 3], [2 5 NaN]); v = axis; fprintf('%g ', v)");
    assert_eq!(r.err, None);
    let v: Vec<f64> = r
        .out
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(v.len(), 4);
    assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
    assert!(
        v[0] <= 1.0 && v[1] >= 3.0 && v[2] <= 2.0 && v[3] >= 5.0,
        "{v:?}"
    );
    // Each coordinate's limits come from its own finite values (MATLAB's
    // XLim/YLim ignore NaN): x in 1..3, y in 2..5.
    let r = run("plot([1 NaN 3], [2 5 NaN]); axis tight; fprintf('%g ', axis)");
    assert_eq!(r.out.trim(), "1 3 2 5");
    let r = run("plot([], []); axis tight; fprintf('%g ', axis)");
    assert_eq!(r.err, None);
    assert_eq!(r.out.trim(), "0 1 0 1");
}

#[test]
fn hostile_labels_do_not_hurt() {
    let n = 100_000;
    let braces = format!("{}x{}", "{".repeat(n), "}".repeat(n));
    let scripts = format!("{}x{}", "^{".repeat(n), "}".repeat(n));
    let open_scripts = "_{".repeat(n);
    let fracs = format!("{}1{}", "\\frac{".repeat(n), "}{2}".repeat(n));
    let accents = format!("{}x{}", "\\dot{".repeat(n), "}".repeat(n));
    let slashes = "\\".repeat(n);
    let huge = "x".repeat(1_000_000);
    for (k, label) in [braces, scripts, open_scripts, fracs, accents, slashes, huge]
        .into_iter()
        .enumerate()
    {
        let src = format!(
            "plot(1:3); title('{label}'); xlabel('{label}'); ylabel('{label}'); \
             legend('{label}'); sgtitle('{label}'); text(2, 2, '{label}')"
        );
        let r = run(&src);
        assert_eq!(r.err, None, "label {k}");
        let fig = &r.figures.open()[0];
        let start = std::time::Instant::now();
        // Six copies of the label: drawn cut short, not a megabyte each.
        let svg = render::svg(fig).expect("svg");
        assert!(svg.len() < 100_000, "label {k}: {} bytes of SVG", svg.len());
        assert!(braille::render(fig, false).len() < 20_000, "label {k}");
        renders(fig, (800, 600));
        assert!(
            start.elapsed().as_secs() < 5,
            "label {k} took {:?}",
            start.elapsed()
        );
    }
    // Lone and trailing backslashes, unknown commands, stray closers.
    for label in [
        "\\",
        "a\\",
        "\\\\",
        "}{",
        "\\unknown{x}",
        "^",
        "_",
        "x^{",
        "$$",
        "\\frac",
        "\\sqrt",
    ] {
        let converted = odelab::plot::tex::to_unicode(label);
        let _ = converted;
        let src = format!("plot(1:2); title('{label}'); xlabel('{label}')");
        let r = run(&src);
        assert_eq!(r.err, None, "{label}");
        renders(&r.figures.open()[0], (800, 600));
    }
}

#[test]
fn tex_subset_converts() {
    use odelab::plot::tex::to_unicode;
    // Hand-written expectations from the TeX names.
    assert_eq!(to_unicode("\\theta"), "θ");
    assert_eq!(to_unicode("\\omega_n"), "ωₙ");
    assert_eq!(to_unicode("\\zeta = 0.2"), "ζ = 0.2");
    assert_eq!(to_unicode("x^2"), "x²");
    assert_eq!(to_unicode("s^{-1}"), "s⁻¹");
    assert_eq!(to_unicode("\\Delta t"), "Δ t");
    assert_eq!(to_unicode("45\\circ"), "45°");
    // TeX with nothing to convert is kept.
    assert_eq!(to_unicode("plain text (m)"), "plain text (m)");
}

// ------------------------------------------------------------------ files

#[test]
fn saveas_png_and_svg() {
    let dir = TempDir::new("save");
    let png = dir.lit("resp.png");
    let svg = dir.lit("resp.svg");
    let src = format!(
        "t = linspace(0, 5, 200); plot(t, sin(4*t)); title('Free vibration'); \
         xlabel('\\theta (rad)'); ylabel('x & y < 1'); legend('x(t)'); \
         saveas(gcf, {png}); saveas(gcf, {svg})"
    );
    let r = run(&src);
    assert_eq!(r.err, None);
    let bytes = std::fs::read(dir.path("resp.png")).expect("the PNG is written");
    assert_eq!(png_size(&bytes), (800, 600));
    let text = std::fs::read_to_string(dir.path("resp.svg")).expect("the SVG is written");
    svg_ok(&text);
    assert!(
        svg_has_text(&text, "Free vibration"),
        "the title is in the SVG"
    );
    assert!(text.contains('θ'), "\\theta becomes θ in the SVG");
    assert!(!text.contains("\\theta"));
    assert!(text.contains("x &amp; y &lt; 1"), "text is escaped as XML");
    assert!(text.contains(r#"width="800""#) && text.contains(r#"height="600""#));
    dir.no_temporaries();
    assert_eq!(
        dir.names(),
        vec!["resp.png".to_string(), "resp.svg".to_string()]
    );
}

#[test]
fn print_and_exportgraphics_name_their_files() {
    let dir = TempDir::new("print");
    let src = format!(
        "plot(1:3); print('-dsvg', {a}); print('-dpng', {b}); print -dpng {c}; \
         saveas(gcf, {d}, 'svg'); exportgraphics(gcf, {e}, 'Resolution', 300); \
         figure(2); plot(3:-1:1); print(2, '-dsvg', {f}); print('-f2', '-dpng', {g})",
        a = dir.lit("a"),
        b = dir.lit("b.png"),
        c = dir.path("c").display(),
        d = dir.lit("d"),
        e = dir.lit("e.png"),
        f = dir.lit("f"),
        g = dir.lit("g"),
    );
    let r = run(&src);
    assert_eq!(r.err, None);
    assert_eq!(
        dir.names(),
        ["a.svg", "b.png", "c.png", "d.svg", "e.png", "f.svg", "g.png"]
    );
    svg_ok(&std::fs::read_to_string(dir.path("a.svg")).expect("a.svg"));
    assert_eq!(
        png_size(&std::fs::read(dir.path("c.png")).expect("c.png")),
        (800, 600)
    );
    dir.no_temporaries();
}

#[test]
fn saving_again_replaces_the_file_atomically() {
    let dir = TempDir::new("again");
    let p = dir.lit("f.svg");
    let r = run(&format!(
        "plot(1:3); title('one'); saveas(gcf, {p}); title('two'); saveas(gcf, {p})"
    ));
    assert_eq!(r.err, None);
    let text = std::fs::read_to_string(dir.path("f.svg")).expect("f.svg");
    assert!(svg_has_text(&text, "two") && !svg_has_text(&text, "one"));
    dir.no_temporaries();
    assert_eq!(dir.names(), vec!["f.svg".to_string()]);
}

#[test]
fn many_panels_make_a_larger_picture() {
    // 2×3 panels: the figure stays 800×600 wide enough; 4×4 grows.
    let f = figs("for k = 1:6, subplot(2, 3, k); plot(1:k); title(sprintf('p%d', k)); end");
    assert_eq!(f.open()[0].axes.len(), 6);
    let size = render::size(&f.open()[0]);
    assert!(size.0 >= 800 && size.1 >= 600, "{size:?}");
    renders(&f.open()[0], size);
    let svg = render::svg(&f.open()[0]).expect("svg");
    for k in 1..=6 {
        assert!(svg_has_text(&svg, &format!("p{k}")), "panel {k}'s title");
    }
    let f = figs("for k = 1:1024, subplot(32, 32, k); plot([0 1], [k k]); end");
    assert_eq!(f.open()[0].axes.len(), 1024);
    let fig = &f.open()[0];
    let size = render::size(fig);
    assert!(size.0 >= 800 && size.1 >= 600 && size.0 <= 4000 && size.1 <= 4000);
    renders(fig, size);
}

// ------------------------------------------------------------ rendering

#[test]
fn rendering_survives_awkward_data() {
    let lin = Scale::Linear;
    let log = Scale::Log;
    let cases: Vec<(&str, Figure)> = vec![
        ("empty axes", model(&[], lin, lin)),
        (
            "constant",
            model(&[(vec![0.0, 1.0, 2.0], vec![3.0; 3])], lin, lin),
        ),
        (
            "constant zero",
            model(&[(vec![0.0, 1.0], vec![0.0; 2])], lin, lin),
        ),
        (
            "all NaN",
            model(&[(vec![f64::NAN; 3], vec![f64::NAN; 3])], lin, lin),
        ),
        (
            "Inf",
            model(
                &[(
                    vec![0.0, 1.0, 2.0],
                    vec![f64::INFINITY, 1.0, f64::NEG_INFINITY],
                )],
                lin,
                lin,
            ),
        ),
        (
            "log with nonpositive",
            model(
                &[(vec![-1.0, 0.0, 1.0, 10.0], vec![-5.0, 0.0, 2.0, 100.0])],
                log,
                log,
            ),
        ),
        (
            "log all nonpositive",
            model(&[(vec![1.0, 2.0], vec![-1.0, 0.0])], lin, log),
        ),
        (
            "1e300",
            model(&[(vec![0.0, 1.0], vec![-1e300, 1e300])], lin, lin),
        ),
        (
            "1e308 both axes",
            model(
                &[(vec![-1.7e308, 1.7e308], vec![-1.7e308, 1.7e308])],
                lin,
                lin,
            ),
        ),
        (
            "tiny span",
            model(&[(vec![0.0, 1.0], vec![1.0, 1.0 + 1e-15])], lin, lin),
        ),
        (
            "denormals",
            model(&[(vec![0.0, 1.0], vec![0.0, 1e-310])], lin, lin),
        ),
        (
            "1e300 on log",
            model(&[(vec![1e-300, 1e300], vec![1e-300, 1e300])], log, log),
        ),
        (
            "smallest denormal on log",
            model(&[(vec![1.0, 2.0], vec![5e-324, 1.0])], lin, log),
        ),
        (
            "largest float on log",
            model(&[(vec![1.0, 2.0], vec![f64::MAX, f64::MAX])], log, log),
        ),
        ("single point", model(&[(vec![2.0], vec![3.0])], lin, lin)),
        ("empty series", model(&[(vec![], vec![])], lin, lin)),
    ];
    for (name, fig) in &cases {
        let start = std::time::Instant::now();
        let svg = render::svg(fig).unwrap_or_else(|e| panic!("{name}: {e}"));
        svg_ok(&svg);
        let png = render::png(fig).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(png_size(&png), (800, 600), "{name}");
        let text = braille::render(fig, false);
        assert_eq!(text.lines().count(), braille::ROWS + 2, "{name}: {text}");
        assert!(
            start.elapsed().as_secs() < 20,
            "{name} took {:?}",
            start.elapsed()
        );
    }
}

#[test]
fn awkward_data_through_the_language() {
    // The same cases as a student would type them, with labels, legends,
    // grids and log axes, saved through the renderer.
    for src in [
        "plot(1e300*[1 -1 1])",
        "semilogy(0:3, [0 -1 1 10]); grid on",
        "loglog([0 0], [0 0]); legend('zero')",
        "plot(5); legend('one point')",
        "stem([0 0 0]); axis tight",
        "stairs(NaN(1, 4))",
        "plot([1 2], [Inf -Inf]); legend show",
        "plot(1:3); axis([0 1e-320 0 1])",
        "plot(1:3); xlim([1e300 1.7e308])",
        "semilogx(1:3); xlim([1e-300 1e300])",
        "plot(1:3); axis equal; xlim([0 1e-300])",
        "x = linspace(0, 1, 100000); plot(x, sin(50*x)); legend('dense')",
        "scatter(rand(1, 1000), rand(1, 1000)); legend('cloud', 'Location', 'best')",
        "plot(1:3); text(NaN, Inf, 'lost'); text(1e300, 2, 'far')",
    ] {
        let r = run(src);
        assert_eq!(r.err, None, "{src}");
        let fig = &r.figures.open()[0];
        let start = std::time::Instant::now();
        renders(fig, (800, 600));
        assert!(
            start.elapsed().as_secs() < 20,
            "{src} took {:?}",
            start.elapsed()
        );
    }
}

#[test]
fn a_hundred_thousand_points_render_quickly_enough() {
    let n = 100_000;
    let x: Vec<f64> = (0..n).map(|k| k as f64 / n as f64).collect();
    let y: Vec<f64> = x.iter().map(|v| (40.0 * v).sin()).collect();
    let mut f = model(&[(x, y)], Scale::Linear, Scale::Linear);
    f.axes[0].legend = Some(odelab::plot::Legend {
        labels: vec!["sin".into()],
        location: LegendLocation::Best,
        covered: 1,
    });
    let start = std::time::Instant::now();
    renders(&f, (800, 600));
    assert!(start.elapsed().as_secs() < 20, "took {:?}", start.elapsed());
}

#[test]
fn the_legend_best_location_avoids_the_data() {
    // Arches between y = 0.55 and 1 every π/200 ≈ 0.016 in x (about 11 px
    // of the ~720 px box) cross any legend-sized box in the top band; with
    // y shown from 0 to 1 the lower half is empty, so 'best' is a lower
    // corner.
    let x: Vec<f64> = (0..=4000).map(|k| k as f64 / 4000.0).collect();
    let y: Vec<f64> = x
        .iter()
        .map(|v| 0.55 + 0.45 * (200.0 * v).sin().abs())
        .collect();
    let mut f = model(&[(x, y)], Scale::Linear, Scale::Linear);
    f.axes[0].ylim = Limits::Manual(0.0, 1.0);
    f.axes[0].legend = Some(odelab::plot::Legend {
        labels: vec!["top".into()],
        location: LegendLocation::Best,
        covered: 1,
    });
    let svg = render::svg(&f).expect("svg");
    // The legend's text sits in the lower half: its y coordinate is more
    // than half of the 600 px height.
    let at = svg.find(">\ntop\n</text>").expect("the legend text");
    let tag_start = svg[..at].rfind("<text").expect("a text element");
    let tag = &svg[tag_start..at];
    let y: f64 = tag
        .split("y=\"")
        .nth(1)
        .and_then(|s| s.split('"').next())
        .and_then(|s| s.parse().ok())
        .expect("a y attribute");
    assert!(y > 300.0, "legend at y = {y}: {tag}");
}

// ---------------------------------------------------------------- braille

/// The 64 braille cells of each of the 16 rows, after the frame's `│`.
fn cells(text: &str) -> Vec<Vec<char>> {
    text.lines()
        .filter_map(|l| {
            l.split_once('│')
                .map(|(_, rest)| rest.chars().collect::<Vec<char>>())
        })
        .collect()
}

#[test]
fn braille_of_a_horizontal_line() {
    // y = 0 on ylim [-1 2]: the canvas is 64 dots high (rows 0..63, top
    // down), so y = 0 sits at 63 − (0 − (−1))/3 · 63 = 42: cell row 10,
    // dot row 2 of its four, which is braille dots 3 and 6 (0x04 | 0x20)
    // in every column: '⠤'.
    let f = figs("plot([0 1], [0 0]); ylim([-1 2])");
    let text = braille::render(&f.open()[0], false);
    let rows = cells(&text);
    assert_eq!(rows.len(), braille::ROWS);
    for (r, row) in rows.iter().enumerate() {
        assert_eq!(row.len(), braille::COLS, "row {r}");
        let expected = if r == 10 { '⠤' } else { '\u{2800}' };
        assert!(row.iter().all(|&c| c == expected), "row {r}: {row:?}");
    }
    assert!(text.contains('└'));
}

#[test]
fn braille_of_a_vertical_and_a_diagonal_line() {
    // x = 63 on xlim [0 127] is dot column 63 of 128: cell 31, its right
    // column (dots 4 5 6 8 = 0x08 0x10 0x20 0x80 → '⢸') in every row.
    let f = figs("plot([63 63], [0 1]); xlim([0 127])");
    let rows = cells(&braille::render(&f.open()[0], false));
    for (r, row) in rows.iter().enumerate() {
        for (c, &ch) in row.iter().enumerate() {
            let expected = if c == 31 { '⢸' } else { '\u{2800}' };
            assert_eq!(ch, expected, "row {r}, column {c}");
        }
    }
    // The diagonal from (0, 0) to (1, 1): the bottom-left cell holds the
    // two lowest dots (x = 0 and x = 1 at dot row 63, 0x40 | 0x80 → '⣀'),
    // the top-right cell the two highest (x = 126, 127 at dot row 0,
    // 0x01 | 0x08 → '⠉'); the other corners are empty.
    let f = figs("plot([0 1], [0 1])");
    let rows = cells(&braille::render(&f.open()[0], false));
    assert_eq!(rows[15][0], '⣀');
    assert_eq!(rows[0][63], '⠉');
    assert_eq!(rows[0][0], '\u{2800}');
    assert_eq!(rows[15][63], '\u{2800}');
    // One dot per dot column: every cell column has exactly two dots.
    for c in 0..braille::COLS {
        let dots: u32 = rows
            .iter()
            .map(|row| (row[c] as u32 - 0x2800).count_ones())
            .sum();
        assert_eq!(dots, 2, "column {c}");
    }
}

#[test]
fn braille_frame_title_legend_and_colour() {
    let f = figs("plot([0 1], [0 1]); title('\\omega_n'); legend('x'); xlabel('t')");
    let text = braille::render(&f.open()[0], false);
    let first = text.lines().next().unwrap_or("");
    assert!(first.trim_end().ends_with("ωₙ"), "{first}");
    assert!(text.contains("x: t"));
    assert!(!text.contains('\x1b'), "no colour codes when colour is off");
    let coloured = braille::render(&f.open()[0], true);
    let c = matlab_order()[0];
    assert!(coloured.contains(&format!("\x1b[38;2;{};{};{}m", c.0, c.1, c.2)));
    // Panels are stacked: two subplots give two frames.
    let f = figs("subplot(2,1,1); plot(1:2); subplot(2,1,2); plot(2:-1:1)");
    let text = braille::render(&f.open()[0], false);
    assert_eq!(text.matches('└').count(), 2);
}

#[test]
fn a_figure_call_in_a_long_loop_is_stopped_with_a_clear_error() {
    // 1000 figures may be open; the 1001st is refused, reusing one is not.
    let (_, err) =
        odelab::session::eval_to_string("for k = 1:1000, figure; end; figure(1); plot(1:3)");
    assert_eq!(err, None);
    let (_, err) = odelab::session::eval_to_string("for k = 1:1001, figure; end");
    let err = err.expect("an error");
    assert!(err.contains("1000 figures are open already"), "{err}");
    assert!(err.contains('^'), "{err}");
}

#[test]
fn lines_added_after_legend_join_it_as_matlab_autoupdate_does() {
    // MATLAB: legend('a') over two lines labels only the first; a line
    // plotted later under hold gets 'data3' (or its DisplayName).
    let mut interp = odelab::lang::Interp::new(Box::new(std::io::sink()));
    odelab::session::run_source(
        &mut interp,
        "plot(1:3); hold on; plot(2:4); legend('a'); plot(3:5); plot(4:6, 'DisplayName', 'late')",
    )
    .expect("runs");
    let ax = &interp.ctx.figures.open()[0].axes[0];
    let entries: Vec<(String, usize)> = ax.legend_entries();
    assert_eq!(
        entries,
        vec![
            ("a".to_string(), 0),
            ("data3".to_string(), 2),
            ("late".to_string(), 3)
        ]
    );
}
