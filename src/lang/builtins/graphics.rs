//! Figure commands, accepted so that course scripts run: `figure`, `plot`,
//! `hold`, `xlabel`, `legend`, `subplot`, ...
//!
//! Owns: their names, arity and help. Until the plotting layer exists
//! (issue 8) they check nothing and draw nothing; they must never fail a
//! script that calls them correctly.

use super::super::error::EvalResult;
use super::super::interp::Ctx;
use super::super::value::Value;
use super::{pure, Builtin, Outputs, VARIADIC};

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
    pure("figure", 0, VARIADIC, "figure, figure(n): start a figure (drawing comes with the plotting layer)", accept),
    pure("plot", 0, VARIADIC, "plot(x, y, spec, ...): line plot (drawing comes with the plotting layer)", accept),
    pure("semilogx", 0, VARIADIC, "semilogx(x, y): plot with a log x axis", accept),
    pure("semilogy", 0, VARIADIC, "semilogy(x, y): plot with a log y axis", accept),
    pure("loglog", 0, VARIADIC, "loglog(x, y): plot with log axes", accept),
    pure("stem", 0, VARIADIC, "stem(x, y): stem plot", accept),
    pure("subplot", 0, VARIADIC, "subplot(m, n, p): choose a panel of an m-by-n grid", accept),
    pure("hold", 0, 1, "hold on | hold off: keep lines when plotting again", accept),
    pure("grid", 0, 2, "grid on | grid off: grid lines", accept),
    pure("axis", 0, VARIADIC, "axis([x0 x1 y0 y1]), axis tight, axis equal", accept),
    pure("xlabel", 0, VARIADIC, "xlabel(text): label the x axis", accept),
    pure("ylabel", 0, VARIADIC, "ylabel(text): label the y axis", accept),
    pure("zlabel", 0, VARIADIC, "zlabel(text): label the z axis", accept),
    pure("title", 0, VARIADIC, "title(text): title of the axes", accept),
    pure("legend", 0, VARIADIC, "legend(labels...): legend of the lines", accept),
    pure("text", 0, VARIADIC, "text(x, y, str): text on the axes", accept),
    pure("close", 0, VARIADIC, "close, close all: close figures", accept),
    pure("clf", 0, VARIADIC, "clf: clear the figure", accept),
    pure("gcf", 0, 0, "gcf: the current figure", accept),
    pure("gca", 0, 0, "gca: the current axes", accept),
    pure("saveas", 0, VARIADIC, "saveas(fig, file): save a figure", accept),
    pure("print", 0, VARIADIC, "print('-dpng', file): save the current figure", accept),
    pure("set", 0, VARIADIC, "set(handle, name, value, ...): set graphics properties", accept),
    pure("colorbar", 0, VARIADIC, "colorbar: show a colour scale", accept),
    pure("line", 0, VARIADIC, "line(x, y, ...): draw a line", accept),
    pure("patch", 0, VARIADIC, "patch(x, y, c): draw a filled polygon", accept),
    pure("fill", 0, VARIADIC, "fill(x, y, c): draw a filled polygon", accept),
    pure("area", 0, VARIADIC, "area(x, y): filled area plot", accept),
    pure("bar", 0, VARIADIC, "bar(x, y): bar chart", accept),
    pure("stairs", 0, VARIADIC, "stairs(x, y): staircase plot", accept),
    pure("scatter", 0, VARIADIC, "scatter(x, y): scatter plot", accept),
    pure("plot3", 0, VARIADIC, "plot3(x, y, z): 3-D line plot", accept),
    pure("surf", 0, VARIADIC, "surf(X, Y, Z): surface plot", accept),
    pure("mesh", 0, VARIADIC, "mesh(X, Y, Z): mesh plot", accept),
    pure("contour", 0, VARIADIC, "contour(X, Y, Z): contour plot", accept),
    pure("view", 0, VARIADIC, "view(az, el): 3-D viewpoint", accept),
    pure("xlim", 0, VARIADIC, "xlim([a b]): x-axis limits", accept),
    pure("ylim", 0, VARIADIC, "ylim([a b]): y-axis limits", accept),
    pure("zlim", 0, VARIADIC, "zlim([a b]): z-axis limits", accept),
    pure("xticks", 0, VARIADIC, "xticks(v): x tick positions", accept),
    pure("yticks", 0, VARIADIC, "yticks(v): y tick positions", accept),
    pure("colormap", 0, VARIADIC, "colormap(name): colour map", accept),
    pure("shg", 0, 0, "shg: show the current figure", accept),
    pure("exportgraphics", 0, VARIADIC, "exportgraphics(fig, file): save a figure", accept),
    pure("sgtitle", 0, VARIADIC, "sgtitle(text): title over subplots", accept),
];
