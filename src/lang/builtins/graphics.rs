//! Figure commands: `figure`, `plot` and its log variants, `subplot`,
//! `hold`, `grid`, `axis`, labels, `legend`, `fplot`, and saving
//! (`saveas`, `print`, `exportgraphics`).
//!
//! Owns: turning MATLAB's arguments into calls on the figure model in
//! `ctx.figures` (`crate::plot`). It must not draw or lay anything out;
//! `plot::render` does, when a file is saved or a run ends. Commands with
//! no drawing yet (`surf`, `bar`, ...) accept their arguments and draw
//! nothing, and say so in their help.

mod axes;
mod export;
mod series;

use super::super::error::EvalResult;
use super::super::interp::Ctx;
use super::super::value::Value;
use super::{higher, pure, Builtin, Outputs, VARIADIC};

fn accept(_: &mut Ctx, _: &[Value], nargout: usize) -> EvalResult<Outputs> {
    // Functions that return a graphics handle give figure 1.
    Ok(if nargout > 0 {
        Value::Num(1.0).into()
    } else {
        Outputs::None
    })
}

#[rustfmt::skip]
pub const BUILTINS: &[Builtin] = &[
    pure("figure", 0, VARIADIC, "figure, figure(n): start a new figure, or make figure n current\n  h = figure returns its number", axes::figure),
    pure("plot", 0, VARIADIC, "plot(y), plot(x, y), plot(x1, y1, 'r--', x2, y2, ..., 'LineWidth', 2): line plot\n  specs: colours r g b c m y k w, markers o + * . x s d ^ v > < p h, lines - -- : -.\n  properties: LineWidth, MarkerSize, Color, LineStyle, Marker, DisplayName", series::plot),
    pure("semilogx", 0, VARIADIC, "semilogx(x, y, ...): plot with a log x axis", series::semilogx),
    pure("semilogy", 0, VARIADIC, "semilogy(x, y, ...): plot with a log y axis", series::semilogy),
    pure("loglog", 0, VARIADIC, "loglog(x, y, ...): plot with log axes", series::loglog),
    pure("stem", 0, VARIADIC, "stem(x, y, ...): stems from zero with a circle at each value", series::stem),
    pure("stairs", 0, VARIADIC, "stairs(x, y, ...): staircase plot", series::stairs),
    pure("scatter", 0, VARIADIC, "scatter(x, y): markers at the points, no line", series::scatter),
    pure("line", 0, VARIADIC, "line(x, y, ...): add a line to the current axes (never clears them)", series::line),
    higher("fplot", 1, VARIADIC, "fplot(f), fplot(f, [a b], spec, ...): plot a symbolic expression or a function of one variable on [a b] (default [-5 5])", series::fplot),
    pure("subplot", 1, 3, "subplot(m, n, p), subplot(mnp): choose panel p of an m-by-n grid (p may be a vector of cells to span)", axes::subplot),
    pure("hold", 0, 1, "hold on | hold off | hold: keep what is drawn when plotting again", axes::hold),
    pure("grid", 0, 2, "grid on | grid off | grid minor | grid: grid lines", axes::grid),
    pure("axis", 0, VARIADIC, "axis([x0 x1 y0 y1]), axis tight, axis equal, axis auto, axis normal\n  v = axis returns the current limits", axes::axis),
    pure("xlim", 0, 1, "xlim([a b]), xlim auto, xlim tight; v = xlim", axes::xlim),
    pure("ylim", 0, 1, "ylim([a b]), ylim auto, ylim tight; v = ylim", axes::ylim),
    pure("xlabel", 1, VARIADIC, "xlabel(text): label the x axis (TeX: \\theta, \\omega_n, \\dot{x}, s^{-1})", axes::xlabel),
    pure("ylabel", 1, VARIADIC, "ylabel(text): label the y axis", axes::ylabel),
    pure("title", 1, VARIADIC, "title(text): title of the current axes", axes::title),
    pure("sgtitle", 1, VARIADIC, "sgtitle(text): title over every panel of the figure", axes::sgtitle),
    pure("legend", 0, VARIADIC, "legend(l1, l2, ...), legend({l1, l2}), legend(..., 'Location', 'northeast'), legend off\n  default location 'best': the corner that hides the fewest points", axes::legend),
    pure("text", 3, VARIADIC, "text(x, y, str): text at a point of the current axes", axes::text),
    pure("close", 0, 1, "close, close(n), close all: close figures", axes::close),
    pure("clf", 0, 1, "clf: clear the current figure", axes::clf),
    pure("gcf", 0, 0, "gcf: the current figure's number (created if none)", axes::gcf),
    pure("gca", 0, 0, "gca: the current axes (its figure's number)", axes::gcf),
    pure("saveas", 2, 3, "saveas(fig, 'file.png'), saveas(fig, 'file', 'svg'): save a figure as PNG or SVG", export::saveas),
    pure("print", 0, VARIADIC, "print('-dpng', 'file'), print -dsvg file, print(fig, '-dpng', 'file'): save a figure", export::print),
    pure("exportgraphics", 2, VARIADIC, "exportgraphics(fig, 'file.png', ...): save a figure (options such as 'Resolution' are accepted)", export::exportgraphics),
    pure("shg", 0, 0, "shg: show the current figure (figures are drawn when saved, at the end of a run, or inline in the REPL)", accept),
    pure("zlabel", 0, VARIADIC, "zlabel(text): accepted; odelab draws no 3-D axes", accept),
    pure("set", 0, VARIADIC, "set(handle, name, value, ...): accepted; graphics properties are set through the plotting commands", accept),
    pure("colorbar", 0, VARIADIC, "colorbar: accepted; draws nothing", accept),
    pure("patch", 0, VARIADIC, "patch(x, y, c): accepted; draws nothing", accept),
    pure("fill", 0, VARIADIC, "fill(x, y, c): accepted; draws nothing", accept),
    pure("area", 0, VARIADIC, "area(x, y): accepted; draws nothing", accept),
    pure("bar", 0, VARIADIC, "bar(x, y): accepted; draws nothing", accept),
    pure("plot3", 0, VARIADIC, "plot3(x, y, z): accepted; odelab draws no 3-D axes", accept),
    pure("surf", 0, VARIADIC, "surf(X, Y, Z): accepted; odelab draws no 3-D axes", accept),
    pure("mesh", 0, VARIADIC, "mesh(X, Y, Z): accepted; odelab draws no 3-D axes", accept),
    pure("contour", 0, VARIADIC, "contour(X, Y, Z): accepted; draws nothing", accept),
    pure("view", 0, VARIADIC, "view(az, el): accepted; odelab draws no 3-D axes", accept),
    pure("zlim", 0, VARIADIC, "zlim([a b]): accepted; odelab draws no 3-D axes", accept),
    pure("xticks", 0, VARIADIC, "xticks(v): accepted; ticks are chosen automatically", accept),
    pure("yticks", 0, VARIADIC, "yticks(v): accepted; ticks are chosen automatically", accept),
    pure("colormap", 0, VARIADIC, "colormap(name): accepted; draws nothing", accept),
    pure("drawnow", 0, VARIADIC, "drawnow: accepted (nothing is animated)", accept),
];
