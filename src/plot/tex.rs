//! The TeX subset of MATLAB's default `'tex'` interpreter (and the simple
//! part of `'latex'`), turned into Unicode for drawing: `\theta` → θ,
//! `\dot{x}` → ẋ, `\omega_n` → ωₙ, `s^{-1}` → s⁻¹, `90^\circ` → 90°.
//!
//! Owns: the translation table. It must never fail: an unknown command is
//! kept as typed (MATLAB prints it literally too), unbalanced braces are
//! read as far as they go.

/// The Unicode text a TeX-subset label shows.
pub fn to_unicode(text: &str) -> String {
    nested(text, 0)
}

/// The most characters a label shows: far more than fit across the widest
/// figure, and few enough that a hostile label (a megabyte of text) costs
/// nothing to lay out.
pub const MAX_LABEL_CHARS: usize = 500;

/// The text a label is drawn with: [`to_unicode`] of (at most the first
/// few thousand characters of) `text`, cut to [`MAX_LABEL_CHARS`] with an
/// ellipsis.
pub fn label(text: &str) -> String {
    let head: String = text.chars().take(8 * MAX_LABEL_CHARS).collect();
    let cut = head.len() < text.len();
    let shown = to_unicode(&head);
    if shown.chars().count() > MAX_LABEL_CHARS || cut {
        let mut short: String = shown.chars().take(MAX_LABEL_CHARS - 1).collect();
        short.push('…');
        short
    } else {
        shown
    }
}

/// Groups nest at most this deep; deeper ones are shown as typed, so a
/// hostile label cannot exhaust the stack.
const MAX_DEPTH: usize = 16;

fn nested(text: &str, depth: usize) -> String {
    if depth > MAX_DEPTH {
        return text.to_string();
    }
    // '$...$' (the 'latex' interpreter's math mode) reads the same here.
    let text = text.replace('$', "");
    let chars: Vec<char> = text.chars().collect();
    let mut out = String::with_capacity(text.len());
    let mut k = 0;
    while k < chars.len() {
        let c = chars[k];
        k += 1;
        match c {
            '\\' => {
                let start = k;
                while k < chars.len() && chars[k].is_ascii_alphabetic() {
                    k += 1;
                }
                let name: String = chars[start..k].iter().collect();
                if name.is_empty() {
                    // '\\', '\{', '\_', '\^', '\,' ...
                    if let Some(&next) = chars.get(k) {
                        k += 1;
                        match next {
                            ',' | ';' | ' ' => out.push(' '),
                            '!' => {}
                            other => out.push(other),
                        }
                    }
                    continue;
                }
                command(&name, &chars, &mut k, &mut out, depth);
            }
            '^' | '_' => {
                let arg = argument(&chars, &mut k);
                let arg = nested(&arg, depth + 1);
                let script = |ch: char| {
                    if c == '^' {
                        superscript(ch)
                    } else {
                        subscript(ch)
                    }
                };
                // All or nothing: a half-raised exponent misreads worse
                // than a plain one.
                match arg.chars().map(script).collect::<Option<String>>() {
                    Some(raised) => out.push_str(&raised),
                    None if arg.chars().count() == 1 => {
                        out.push(c);
                        out.push_str(&arg);
                    }
                    None => {
                        out.push(c);
                        out.push('(');
                        out.push_str(&arg);
                        out.push(')');
                    }
                }
            }
            '{' | '}' => {}
            other => out.push(other),
        }
    }
    out
}

/// The next argument: a `{...}` group, a `\command`, or one character.
fn argument(chars: &[char], k: &mut usize) -> String {
    while *k < chars.len() && chars[*k] == ' ' {
        *k += 1;
    }
    match chars.get(*k) {
        Some('{') => {
            let mut depth = 0usize;
            let start = *k + 1;
            while *k < chars.len() {
                match chars[*k] {
                    '{' => depth += 1,
                    '}' => {
                        depth -= 1;
                        if depth == 0 {
                            let s: String = chars[start..*k].iter().collect();
                            *k += 1;
                            return s;
                        }
                    }
                    _ => {}
                }
                *k += 1;
            }
            chars[start.min(chars.len())..].iter().collect()
        }
        Some('\\') => {
            let start = *k;
            *k += 1;
            while *k < chars.len() && chars[*k].is_ascii_alphabetic() {
                *k += 1;
            }
            if *k == start + 1 && *k < chars.len() {
                *k += 1;
            }
            chars[start..*k].iter().collect()
        }
        Some(&c) => {
            *k += 1;
            c.to_string()
        }
        None => String::new(),
    }
}

fn command(name: &str, chars: &[char], k: &mut usize, out: &mut String, depth: usize) {
    let to_unicode = |s: &str| nested(s, depth + 1);
    if let Some(symbol) = symbol(name) {
        out.push_str(symbol);
        return;
    }
    let accent = match name {
        "dot" => Some('\u{307}'),
        "ddot" => Some('\u{308}'),
        "hat" => Some('\u{302}'),
        "bar" | "overline" => Some('\u{305}'),
        "tilde" => Some('\u{303}'),
        "vec" => Some('\u{20d7}'),
        _ => None,
    };
    if let Some(mark) = accent {
        let arg = to_unicode(&argument(chars, k));
        // Precomposed letters draw well in every renderer; a combining
        // mark relies on the renderer's shaping.
        let precomposed = match (name, arg.as_str()) {
            ("dot", "x") => Some("ẋ"),
            ("dot", "y") => Some("ẏ"),
            ("dot", "z") => Some("ż"),
            ("dot", "w") => Some("ẇ"),
            ("ddot", "x") => Some("ẍ"),
            ("ddot", "y") => Some("ÿ"),
            ("ddot", "w") => Some("ẅ"),
            _ => None,
        };
        if let Some(p) = precomposed {
            out.push_str(p);
            return;
        }
        out.push_str(&arg);
        if !arg.is_empty() {
            out.push(mark);
        }
        return;
    }
    match name {
        // Font switches and spacing: nothing to show.
        "it" | "bf" | "rm" | "sl" | "mathrm" | "mathit" | "mathbf" | "text" | "textrm" | "mbox"
        | "left" | "right" | "displaystyle" | "quad" | "qquad" => {
            if matches!(name, "quad" | "qquad") {
                out.push(' ');
            }
        }
        "frac" => {
            let num = to_unicode(&argument(chars, k));
            let den = to_unicode(&argument(chars, k));
            let wrap = |s: String| {
                if s.chars().count() > 1 && s.contains(|c: char| "+-−".contains(c)) {
                    format!("({s})")
                } else {
                    s
                }
            };
            out.push_str(&wrap(num));
            out.push('/');
            out.push_str(&wrap(den));
        }
        "sqrt" => {
            let arg = to_unicode(&argument(chars, k));
            out.push('√');
            if arg.chars().count() > 1 {
                out.push('(');
                out.push_str(&arg);
                out.push(')');
            } else {
                out.push_str(&arg);
            }
        }
        "color" | "fontsize" | "fontname" => {
            // \color{red}, \fontsize{12}: the argument is a setting.
            let _ = argument(chars, k);
        }
        other => {
            out.push('\\');
            out.push_str(other);
        }
    }
}

fn symbol(name: &str) -> Option<&'static str> {
    Some(match name {
        "alpha" => "α",
        "beta" => "β",
        "gamma" => "γ",
        "delta" => "δ",
        "epsilon" | "varepsilon" => "ε",
        "zeta" => "ζ",
        "eta" => "η",
        "theta" | "vartheta" => "θ",
        "iota" => "ι",
        "kappa" => "κ",
        "lambda" => "λ",
        "mu" => "μ",
        "nu" => "ν",
        "xi" => "ξ",
        "pi" => "π",
        "rho" => "ρ",
        "sigma" => "σ",
        "tau" => "τ",
        "upsilon" => "υ",
        "phi" | "varphi" => "φ",
        "chi" => "χ",
        "psi" => "ψ",
        "omega" => "ω",
        "Gamma" => "Γ",
        "Delta" => "Δ",
        "Theta" => "Θ",
        "Lambda" => "Λ",
        "Xi" => "Ξ",
        "Pi" => "Π",
        "Sigma" => "Σ",
        "Upsilon" => "Υ",
        "Phi" => "Φ",
        "Psi" => "Ψ",
        "Omega" => "Ω",
        "circ" | "degree" => "°",
        "cdot" => "·",
        "surd" => "√",
        "times" => "×",
        "div" => "÷",
        "pm" => "±",
        "mp" => "∓",
        "infty" => "∞",
        "partial" => "∂",
        "nabla" => "∇",
        "leq" | "le" => "≤",
        "geq" | "ge" => "≥",
        "neq" | "ne" => "≠",
        "approx" => "≈",
        "sim" => "∼",
        "equiv" => "≡",
        "propto" => "∝",
        "rightarrow" | "to" => "→",
        "leftarrow" => "←",
        "Rightarrow" => "⇒",
        "leftrightarrow" => "↔",
        "uparrow" => "↑",
        "downarrow" => "↓",
        "int" => "∫",
        "sum" => "∑",
        "prod" => "∏",
        "ldots" | "dots" | "cdots" => "…",
        "prime" => "′",
        "angle" => "∠",
        "in" => "∈",
        "forall" => "∀",
        "exists" => "∃",
        "sin" => "sin",
        "cos" => "cos",
        "tan" => "tan",
        "exp" => "exp",
        "log" => "log",
        "ln" => "ln",
        _ => return None,
    })
}

fn superscript(c: char) -> Option<char> {
    Some(match c {
        '0' => '⁰',
        '1' => '¹',
        '2' => '²',
        '3' => '³',
        '4' => '⁴',
        '5' => '⁵',
        '6' => '⁶',
        '7' => '⁷',
        '8' => '⁸',
        '9' => '⁹',
        '+' => '⁺',
        '-' | '−' => '⁻',
        '=' => '⁼',
        '(' => '⁽',
        ')' => '⁾',
        'n' => 'ⁿ',
        'i' => 'ⁱ',
        'T' => 'ᵀ',
        't' => 'ᵗ',
        'a' => 'ᵃ',
        'b' => 'ᵇ',
        'c' => 'ᶜ',
        'd' => 'ᵈ',
        'e' => 'ᵉ',
        'k' => 'ᵏ',
        'm' => 'ᵐ',
        'o' => 'ᵒ',
        'p' => 'ᵖ',
        's' => 'ˢ',
        'x' => 'ˣ',
        '°' => '°',
        _ => return None,
    })
}

fn subscript(c: char) -> Option<char> {
    Some(match c {
        '0' => '₀',
        '1' => '₁',
        '2' => '₂',
        '3' => '₃',
        '4' => '₄',
        '5' => '₅',
        '6' => '₆',
        '7' => '₇',
        '8' => '₈',
        '9' => '₉',
        '+' => '₊',
        '-' | '−' => '₋',
        '=' => '₌',
        '(' => '₍',
        ')' => '₎',
        'a' => 'ₐ',
        'e' => 'ₑ',
        'h' => 'ₕ',
        'i' => 'ᵢ',
        'j' => 'ⱼ',
        'k' => 'ₖ',
        'l' => 'ₗ',
        'm' => 'ₘ',
        'n' => 'ₙ',
        'o' => 'ₒ',
        'p' => 'ₚ',
        'r' => 'ᵣ',
        's' => 'ₛ',
        't' => 'ₜ',
        'u' => 'ᵤ',
        'v' => 'ᵥ',
        'x' => 'ₓ',
        _ => return None,
    })
}

#[cfg(test)]
mod tests {
    use super::to_unicode;

    #[test]
    fn greek_accents_scripts() {
        assert_eq!(to_unicode("\\theta(t) (rad)"), "θ(t) (rad)");
        assert_eq!(to_unicode("\\dot{x} (m/s)"), "ẋ (m/s)");
        assert_eq!(to_unicode("\\dot{q}"), "q\u{307}");
        assert_eq!(to_unicode("\\ddot{\\theta}"), "θ\u{308}");
        assert_eq!(to_unicode("\\omega_n = 4 rad/s"), "ωₙ = 4 rad/s");
        assert_eq!(
            to_unicode("Real Axis (seconds^{-1})"),
            "Real Axis (seconds⁻¹)"
        );
        assert_eq!(to_unicode("x^2 + \\zeta^{2}"), "x² + ζ²");
        assert_eq!(to_unicode("90^\\circ"), "90°");
        assert_eq!(to_unicode("$\\frac{F}{2\\sqrt{km}}$"), "F/2√(km)");
        assert_eq!(to_unicode("|H_{11}(\\omega)|"), "|H₁₁(ω)|");
    }

    #[test]
    fn long_labels_are_cut() {
        use super::{label, MAX_LABEL_CHARS};
        assert_eq!(label("\\theta"), "θ");
        assert_eq!(label("\\omega_n"), "ωₙ");
        let long = label(&"ab".repeat(100_000));
        assert_eq!(long.chars().count(), MAX_LABEL_CHARS);
        assert!(long.ends_with('…'));
        // Cut input: an ellipsis even if the converted head is short.
        let fracs = label(&"\\frac{".repeat(100_000));
        assert!(fracs.ends_with('…') && fracs.chars().count() <= MAX_LABEL_CHARS);
    }

    #[test]
    fn unknown_and_broken_input_is_kept() {
        assert_eq!(to_unicode("\\foo x"), "\\foo x");
        assert_eq!(to_unicode("a_{12"), "a₁₂");
        assert_eq!(to_unicode("50\\%"), "50%");
        assert_eq!(to_unicode("trailing \\"), "trailing ");
        assert_eq!(to_unicode("x^"), "x");
        assert_eq!(to_unicode("x_q"), "x_q");
        assert_eq!(to_unicode("e^{-t/\\tau}"), "e^(-t/τ)");
    }
}
