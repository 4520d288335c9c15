//! Axis ranges and tick marks: what MATLAB's automatic limits do (widen the
//! data range to round ticks), `axis tight`, log decades, and tick labels
//! that read well (`0.25`, not `0.25000000000000006`; `10⁻³` on log axes).
//!
//! Owns: the numbers of an axis. It must not draw; the renderers ask it for
//! a range and ticks and place them themselves.
//!
//! The step rule is the classic "nice numbers" one (Heckbert, "Nice
//! numbers for graph labels", Graphics Gems, 1990): steps of 1, 2, 2.5 or
//! 5 times a power of ten, aiming at about six intervals.

use super::figure::{Limits, Scale};

/// The finite values of `v` that the scale can show (positive for log).
pub fn finite_bounds<'a>(
    values: impl Iterator<Item = &'a f64>,
    scale: Scale,
) -> Option<(f64, f64)> {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for &v in values {
        if v.is_finite() && (scale == Scale::Linear || v > 0.0) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    (lo <= hi).then_some((lo, hi))
}

/// The step between ticks for a span, aiming at `target` intervals.
pub fn nice_step(span: f64, target: usize) -> f64 {
    let raw = span / target.max(1) as f64;
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(raw.log10().floor());
    let ratio = raw / mag;
    let nice = [1.0, 2.0, 2.5, 5.0, 10.0]
        .into_iter()
        .find(|n| ratio <= n * (1.0 + 1e-9))
        .unwrap_or(10.0);
    nice * mag
}

/// `hi - lo`, or the largest float when that overflows (data near
/// ±1.8e308), so that steps and ticks stay finite.
pub fn width(lo: f64, hi: f64) -> f64 {
    let w = hi - lo;
    if w.is_finite() {
        w
    } else {
        f64::MAX
    }
}

/// The range an axis shows, from the data bounds and the limit mode.
/// Always finite, increasing, and positive on a log axis.
pub fn axis_range(data: Option<(f64, f64)>, scale: Scale, limits: Limits) -> (f64, f64) {
    let (a, b) = unclamped_range(data, scale, limits);
    let (a, b) = (a.clamp(-f64::MAX, f64::MAX), b.clamp(-f64::MAX, f64::MAX));
    if a < b {
        (a, b)
    } else {
        // Only when rounding ate the difference (spans near 1e-308).
        let (up, down) = match scale {
            Scale::Linear => (a + a.abs().max(1.0), a - a.abs().max(1.0)),
            Scale::Log => (a * 10.0, a / 10.0),
        };
        if up.is_finite() {
            (a, up)
        } else {
            (down, a)
        }
    }
}

fn unclamped_range(data: Option<(f64, f64)>, scale: Scale, limits: Limits) -> (f64, f64) {
    if let Limits::Manual(a, b) = limits {
        if a.is_finite() && b.is_finite() && a < b && (scale == Scale::Linear || a > 0.0) {
            return (a, b);
        }
        // `xlim([0 Inf])`: an infinite end follows the data, as in MATLAB.
        if a < b && !(a.is_finite() && b.is_finite()) {
            let (lo, hi) = unclamped_range(data, scale, Limits::Auto);
            let lo = if a.is_finite() { a } else { lo };
            let hi = if b.is_finite() { b } else { hi };
            if lo < hi && (scale == Scale::Linear || lo > 0.0) {
                return (lo, hi);
            }
        }
    }
    let (lo, hi) = data.unwrap_or(match scale {
        Scale::Linear => (0.0, 1.0),
        Scale::Log => (1.0, 10.0),
    });
    match scale {
        Scale::Linear => {
            let (lo, hi) = if hi - lo <= f64::EPSILON * lo.abs().max(hi.abs()).max(1e-300) {
                // A constant: MATLAB shows it in the middle of a unit span.
                let pad = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
                (lo - pad, hi + pad)
            } else {
                (lo, hi)
            };
            if limits == Limits::Tight {
                return (lo, hi);
            }
            let step = nice_step(width(lo, hi), 6);
            let a = (lo / step + 1e-9).floor() * step;
            let b = (hi / step - 1e-9).ceil() * step;
            // Rounding outwards past the largest float keeps the data end.
            (
                if a.is_finite() { a } else { lo },
                if b.is_finite() { b } else { hi },
            )
        }
        Scale::Log => {
            let (llo, lhi) = (lo.log10(), hi.log10());
            if limits == Limits::Tight && lhi > llo {
                return (lo, hi);
            }
            let mut a = (llo + 1e-9).floor();
            let mut b = (lhi - 1e-9).ceil();
            if b <= a {
                a -= 1.0;
                b += 1.0;
            }
            // 10^-324 is 0 and 10^309 is Inf: stay inside the floats.
            let (a, b) = (a.max(-323.0), b.min(308.0));
            if b <= a {
                return (lo, hi.max(lo * 10.0));
            }
            (10f64.powf(a), 10f64.powf(b))
        }
    }
}

/// Tick positions inside `[lo, hi]`.
pub fn ticks(lo: f64, hi: f64, scale: Scale) -> Vec<f64> {
    match scale {
        Scale::Linear => {
            let step = nice_step(width(lo, hi), 6);
            // Counted in floats first: far from zero, `lo / step` does not
            // fit an integer, and a wrapped count would be endless.
            let first = (lo / step - 1e-9).ceil();
            let last = (hi / step + 1e-9).floor();
            if !(first.is_finite() && last.is_finite()) || last < first || last - first > 100.0 {
                return vec![lo, hi];
            }
            let (first, last) = (first as i64, last as i64);
            (first..=last)
                .map(|k| snap(k as f64 * step, step))
                .filter(|v| v.is_finite())
                .collect()
        }
        Scale::Log => {
            let (a, b) = ((lo.log10() - 1e-9).ceil(), (hi.log10() + 1e-9).floor());
            if !(a.is_finite() && b.is_finite()) || b < a {
                return vec![lo, hi];
            }
            let (a, b) = (a as i64, b as i64);
            let every = ((b - a) / 8 + 1).max(1);
            (a..=b)
                .filter(|k| (k - a) % every == 0)
                .map(|k| 10f64.powi(k as i32))
                .collect()
        }
    }
}

/// Rounding noise removed: `0.30000000000000004` → `0.3` at step 0.1.
fn snap(v: f64, step: f64) -> f64 {
    if v.abs() < step * 1e-9 {
        0.0
    } else {
        v
    }
}

/// The label of a tick at `v` on an axis whose ticks are `step` apart.
pub fn tick_label(v: f64, step: f64, scale: Scale) -> String {
    if scale == Scale::Log {
        let k = v.log10().round();
        if (10f64.powf(k) - v).abs() <= v * 1e-9 {
            return match k as i64 {
                0 => "1".into(),
                1 => "10".into(),
                k => format!("10{}", super::tex::to_unicode(&format!("^{{{k}}}"))),
            };
        }
        return compact(v);
    }
    let v = snap(v, step);
    let big = v.abs().max(step);
    if big >= 1e5 || step < 1e-4 {
        return compact(v);
    }
    let decimals = (-(step.log10() - 1e-9).floor()).max(0.0) as usize;
    // A step of 2.5 × 10^k needs one more digit than its power shows.
    let mantissa = step / 10f64.powf(step.log10().floor());
    let decimals = if (mantissa - 2.5).abs() < 1e-6 {
        decimals + 1
    } else {
        decimals
    };
    let mut text = format!("{v:.decimals$}");
    if text.contains('.') {
        text = text.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if text.starts_with('-') && text[1..].chars().all(|c| c == '0' || c == '.') {
        text[1..].to_string()
    } else {
        text
    }
}

/// Short scientific form: `2e-05` → `2×10⁻⁵`.
fn compact(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    let text = format!("{v:.3e}");
    let Some((mantissa, exp)) = text.split_once('e') else {
        return text;
    };
    let mantissa = mantissa.trim_end_matches('0').trim_end_matches('.');
    let power = super::tex::to_unicode(&format!("10^{{{exp}}}"));
    if mantissa == "1" {
        power
    } else {
        format!("{mantissa}×{power}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_nice() {
        assert_eq!(nice_step(10.0, 5), 2.0);
        assert_eq!(nice_step(1.0, 4), 0.25);
        assert_eq!(nice_step(15.0, 6), 2.5);
        assert_eq!(nice_step(0.3, 6), 0.05);
        assert_eq!(nice_step(7.0, 6), 2.0);
    }

    #[test]
    fn auto_widens_to_ticks_tight_does_not() {
        let data = Some((-1.4993, 1.4999));
        assert_eq!(axis_range(data, Scale::Linear, Limits::Auto), (-1.5, 1.5));
        assert_eq!(
            axis_range(data, Scale::Linear, Limits::Tight),
            (-1.4993, 1.4999)
        );
        assert_eq!(
            axis_range(Some((0.0, 15.0)), Scale::Linear, Limits::Auto),
            (0.0, 15.0)
        );
        assert!(axis_range(Some((3.0, 3.0)), Scale::Linear, Limits::Auto).0 < 3.0);
        assert_eq!(
            axis_range(None, Scale::Linear, Limits::Manual(2.0, 1.0)),
            (0.0, 1.0)
        );
        let (a, b) = axis_range(Some((2e-4, 0.3)), Scale::Log, Limits::Auto);
        assert!((a - 1e-4).abs() < 1e-18 && (b - 1.0).abs() < 1e-12);
        assert_eq!(
            axis_range(Some((5.0, 5.0)), Scale::Log, Limits::Auto),
            (1.0, 10.0)
        );
        assert_eq!(
            axis_range(Some((10.0, 10.0)), Scale::Log, Limits::Auto),
            (1.0, 100.0)
        );
    }

    #[test]
    fn an_infinite_limit_follows_the_data() {
        // Data 1.2..7.9 widens to 0..8 (step 1, hand); [3 Inf] keeps the 3.
        let data = Some((1.2, 7.9));
        assert_eq!(axis_range(data, Scale::Linear, Limits::Auto), (0.0, 8.0));
        assert_eq!(
            axis_range(data, Scale::Linear, Limits::Manual(3.0, f64::INFINITY)),
            (3.0, 8.0)
        );
        assert_eq!(
            axis_range(data, Scale::Linear, Limits::Manual(f64::NEG_INFINITY, 5.0)),
            (0.0, 5.0)
        );
        // An end past the data's other side cannot hold: automatic.
        assert_eq!(
            axis_range(data, Scale::Linear, Limits::Manual(9.0, f64::INFINITY)),
            (0.0, 8.0)
        );
    }

    #[test]
    fn ticks_and_labels() {
        let t = ticks(-1.5, 1.5, Scale::Linear);
        let labels: Vec<String> = t
            .iter()
            .map(|&v| tick_label(v, 0.5, Scale::Linear))
            .collect();
        assert_eq!(labels, ["-1.5", "-1", "-0.5", "0", "0.5", "1", "1.5"]);
        assert_eq!(tick_label(0.75, 0.25, Scale::Linear), "0.75");
        assert_eq!(tick_label(10.0, 2.0, Scale::Linear), "10");
        assert_eq!(tick_label(7.5, 2.5, Scale::Linear), "7.5");
        assert_eq!(tick_label(1e-3, 1.0, Scale::Log), "10⁻³");
        assert_eq!(tick_label(100.0, 1.0, Scale::Log), "10²");
        assert_eq!(tick_label(2e-5, 1e-5, Scale::Linear), "2×10⁻⁵");
        assert_eq!(ticks(1e-3, 1e2, Scale::Log).len(), 6);
        assert_eq!(ticks(1e-30, 1e30, Scale::Log).len(), 8);
    }

    #[test]
    fn extreme_ranges_stay_finite() {
        // Data across nearly all floats: the span overflows.
        let (a, b) = axis_range(Some((-1.7e308, 1.7e308)), Scale::Linear, Limits::Auto);
        assert!(a.is_finite() && b.is_finite() && a <= -1.7e308 && b >= 1.7e308);
        let t = ticks(a, b, Scale::Linear);
        assert!(!t.is_empty() && t.len() <= 101 && t.iter().all(|v| v.is_finite()));
        // A constant at the top of the floats.
        let (a, b) = axis_range(Some((f64::MAX, f64::MAX)), Scale::Linear, Limits::Auto);
        assert!(a.is_finite() && b.is_finite() && a < b);
        let (a, b) = axis_range(Some((f64::MAX, f64::MAX)), Scale::Log, Limits::Auto);
        assert!(a.is_finite() && b.is_finite() && 0.0 < a && a < b);
        // The smallest denormal on a log axis: 10^-324 would be 0.
        let (a, b) = axis_range(Some((5e-324, 1.0)), Scale::Log, Limits::Auto);
        assert!(a > 0.0 && a <= 5e-324 * 10.0 && b == 1.0, "{a} {b}");
        let (a, b) = axis_range(Some((5e-324, 5e-324)), Scale::Log, Limits::Auto);
        assert!(a > 0.0 && b > a);
        let (a, b) = axis_range(Some((1e308, 1.7e308)), Scale::Log, Limits::Auto);
        assert!(b.is_finite() && a < b);
        assert_eq!(ticks(0.0, 1.0, Scale::Log), vec![0.0, 1.0]);
    }

    #[test]
    fn bounds_skip_what_cannot_be_shown() {
        let v = [f64::NAN, -1.0, 0.0, 2.0, f64::INFINITY];
        assert_eq!(finite_bounds(v.iter(), Scale::Linear), Some((-1.0, 2.0)));
        assert_eq!(finite_bounds(v.iter(), Scale::Log), Some((2.0, 2.0)));
        assert_eq!(finite_bounds([f64::NAN].iter(), Scale::Linear), None);
    }
}
