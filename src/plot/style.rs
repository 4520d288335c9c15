//! Line styles: MATLAB's line-spec strings (`'r*-'`, `'bd:'`, `'--o'`),
//! colours by letter, name or RGB triple, and the default colour order.
//!
//! Owns: parsing a spec into a [`Style`]. It must not decide colours that
//! were not asked for: an unset colour is `None` and the axes pick the next
//! one from [`COLOR_ORDER`], as MATLAB's `ColorOrder` does.

/// An RGB colour, components in 0..=255.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Color(pub u8, pub u8, pub u8);

/// MATLAB's default `ColorOrder` (R2014b and later), in 0..=255.
pub const COLOR_ORDER: [Color; 7] = [
    Color(0, 114, 189),
    Color(217, 83, 25),
    Color(237, 177, 32),
    Color(126, 47, 142),
    Color(119, 172, 48),
    Color(77, 190, 238),
    Color(162, 20, 47),
];

impl Color {
    /// The colour of a one-letter code (`r g b c m y k w`): MATLAB's
    /// LineSpec values (`'g'` is `[0 1 0]`, `'y'` is `[1 1 0]`, ...).
    pub fn from_letter(c: char) -> Option<Color> {
        Some(match c {
            'r' => Color(255, 0, 0),
            'g' => Color(0, 255, 0),
            'b' => Color(0, 0, 255),
            'c' => Color(0, 255, 255),
            'm' => Color(255, 0, 255),
            'y' => Color(255, 255, 0),
            'k' => Color(0, 0, 0),
            'w' => Color(255, 255, 255),
            _ => return None,
        })
    }

    /// The colour of a MATLAB colour name (`'red'`, `'black'`, ...) or a
    /// one-letter code, or a hexadecimal code `'#D95319'`.
    pub fn from_name(name: &str) -> Option<Color> {
        let lower = name.to_ascii_lowercase();
        let letter = match lower.as_str() {
            "red" => 'r',
            "green" => 'g',
            "blue" => 'b',
            "cyan" => 'c',
            "magenta" => 'm',
            "yellow" => 'y',
            "black" => 'k',
            "white" => 'w',
            s if s.len() == 1 => s.chars().next().unwrap_or(' '),
            s => return Color::from_hex(s),
        };
        Color::from_letter(letter)
    }

    fn from_hex(s: &str) -> Option<Color> {
        let hex = s.strip_prefix('#')?;
        let digits: Vec<u8> = hex
            .chars()
            .map(|c| c.to_digit(16).map(|d| d as u8))
            .collect::<Option<_>>()?;
        match digits.as_slice() {
            [r, g, b] => Some(Color(r * 17, g * 17, b * 17)),
            [r1, r2, g1, g2, b1, b2] => Some(Color(r1 * 16 + r2, g1 * 16 + g2, b1 * 16 + b2)),
            _ => None,
        }
    }

    /// A colour from an RGB triple in 0..=1, as MATLAB's `[0 0.447 0.741]`.
    pub fn from_unit_rgb(rgb: [f64; 3]) -> Option<Color> {
        let channel = |v: f64| (0.0..=1.0).contains(&v).then(|| (v * 255.0).round() as u8);
        Some(Color(channel(rgb[0])?, channel(rgb[1])?, channel(rgb[2])?))
    }
}

/// How the points of a series are joined.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LineKind {
    /// `-`
    Solid,
    /// `--`
    Dashed,
    /// `:`
    Dotted,
    /// `-.`
    DashDot,
    /// No line (markers only).
    None,
}

/// The symbol drawn at each point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Marker {
    /// No marker.
    None,
    /// `o`
    Circle,
    /// `+`
    Plus,
    /// `*`
    Asterisk,
    /// `.`
    Point,
    /// `x`
    Cross,
    /// `s`
    Square,
    /// `d`
    Diamond,
    /// `^`
    TriangleUp,
    /// `v`
    TriangleDown,
    /// `>`
    TriangleRight,
    /// `<`
    TriangleLeft,
    /// `p`
    Pentagram,
    /// `h`
    Hexagram,
}

impl Marker {
    fn from_char(c: char) -> Option<Marker> {
        Some(match c {
            'o' => Marker::Circle,
            '+' => Marker::Plus,
            '*' => Marker::Asterisk,
            '.' => Marker::Point,
            'x' => Marker::Cross,
            's' => Marker::Square,
            'd' => Marker::Diamond,
            '^' => Marker::TriangleUp,
            'v' => Marker::TriangleDown,
            '>' => Marker::TriangleRight,
            '<' => Marker::TriangleLeft,
            'p' => Marker::Pentagram,
            'h' => Marker::Hexagram,
            _ => return None,
        })
    }

    /// The marker of a `'Marker'` property value (`'o'`, `'square'`, `'none'`).
    pub fn from_name(name: &str) -> Option<Marker> {
        match name.to_ascii_lowercase().as_str() {
            "none" => Some(Marker::None),
            "square" => Some(Marker::Square),
            "diamond" => Some(Marker::Diamond),
            "pentagram" => Some(Marker::Pentagram),
            "hexagram" => Some(Marker::Hexagram),
            "circle" => Some(Marker::Circle),
            s => {
                let mut chars = s.chars();
                match (chars.next(), chars.next()) {
                    (Some(c), None) => Marker::from_char(c),
                    _ => None,
                }
            }
        }
    }
}

impl LineKind {
    /// The line of a `'LineStyle'` property value (`'-'`, `'--'`, `'none'`).
    pub fn from_name(name: &str) -> Option<LineKind> {
        Some(match name {
            "-" => LineKind::Solid,
            "--" => LineKind::Dashed,
            ":" => LineKind::Dotted,
            "-." => LineKind::DashDot,
            "none" | "None" => LineKind::None,
            _ => return None,
        })
    }
}

/// Everything that decides how one series looks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Style {
    /// `None`: the next colour of the axes' colour order.
    pub color: Option<Color>,
    /// The line between points.
    pub line: LineKind,
    /// The symbol at each point.
    pub marker: Marker,
    /// Line width in points (MATLAB's default 0.5; drawn at least 1 px).
    pub width: f64,
    /// Marker size in points (MATLAB's default 6).
    pub marker_size: f64,
}

impl Default for Style {
    fn default() -> Self {
        Style {
            color: None,
            line: LineKind::Solid,
            marker: Marker::None,
            width: 0.5,
            marker_size: 6.0,
        }
    }
}

/// A line spec that is not one: what is wrong and where (a char offset).
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{message}")]
pub struct StyleError {
    /// What is wrong.
    pub message: String,
    /// Offset of the offending character in the spec.
    pub at: usize,
}

impl Style {
    /// Parse a MATLAB line spec: at most one colour letter, one marker and
    /// one line style, in any order. A marker without a line style draws no
    /// line, as MATLAB does (`'o'` is markers only, `'o-'` both).
    pub fn parse_spec(spec: &str) -> Result<Style, StyleError> {
        let mut style = Style::default();
        let mut line = None;
        let mut marker = None;
        let chars: Vec<char> = spec.chars().collect();
        let mut k = 0;
        let twice = |what: &str, at: usize| StyleError {
            message: format!("line spec '{spec}' gives the {what} twice"),
            at,
        };
        while k < chars.len() {
            let c = chars[k];
            if c == '-' || c == ':' {
                if line.is_some() {
                    return Err(twice("line style", k));
                }
                let next = chars.get(k + 1).copied();
                line = Some(match (c, next) {
                    ('-', Some('-')) => {
                        k += 1;
                        LineKind::Dashed
                    }
                    ('-', Some('.')) => {
                        k += 1;
                        LineKind::DashDot
                    }
                    ('-', _) => LineKind::Solid,
                    _ => LineKind::Dotted,
                });
            } else if let Some(color) = Color::from_letter(c) {
                if style.color.is_some() {
                    return Err(twice("colour", k));
                }
                style.color = Some(color);
            } else if let Some(m) = Marker::from_char(c) {
                if marker.is_some() {
                    return Err(twice("marker", k));
                }
                marker = Some(m);
            } else if !c.is_whitespace() {
                return Err(StyleError {
                    message: format!(
                        "'{c}' is not part of a line spec (colours r g b c m y k w, markers o + * . x s d ^ v > < p h, lines - -- : -.)"
                    ),
                    at: k,
                });
            }
            k += 1;
        }
        style.marker = marker.unwrap_or(Marker::None);
        style.line = match (line, marker) {
            (Some(l), _) => l,
            (None, Some(_)) => LineKind::None,
            (None, None) => LineKind::Solid,
        };
        Ok(style)
    }

    /// Whether `text` reads as a line spec (so that `plot(x, y, 'r--')`
    /// and `plot(x, y, 'LineWidth', 2)` can be told apart).
    pub fn is_spec(text: &str) -> bool {
        !text.is_empty() && text.len() <= 4 && Style::parse_spec(text).is_ok()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_in_any_order() {
        let s = Style::parse_spec("r*-").unwrap();
        assert_eq!(s.color, Some(Color(255, 0, 0)));
        assert_eq!(s.marker, Marker::Asterisk);
        assert_eq!(s.line, LineKind::Solid);
        let s = Style::parse_spec("bd:").unwrap();
        assert_eq!((s.marker, s.line), (Marker::Diamond, LineKind::Dotted));
        let s = Style::parse_spec("--o").unwrap();
        assert_eq!(
            (s.marker, s.line, s.color),
            (Marker::Circle, LineKind::Dashed, None)
        );
        assert_eq!(Style::parse_spec("-.k").unwrap().line, LineKind::DashDot);
        // A marker alone draws no line.
        assert_eq!(Style::parse_spec("x").unwrap().line, LineKind::None);
    }

    #[test]
    fn bad_specs_name_the_character() {
        let e = Style::parse_spec("rq").unwrap_err();
        assert_eq!(e.at, 1);
        assert!(e.message.contains("'q'"));
        assert!(Style::parse_spec("rb")
            .unwrap_err()
            .message
            .contains("colour twice"));
        assert!(Style::parse_spec("---").is_err());
        assert!(!Style::is_spec("LineWidth"));
        assert!(Style::is_spec("ro-"));
    }

    #[test]
    fn colours_by_name_and_code() {
        assert_eq!(Color::from_name("Black"), Some(Color(0, 0, 0)));
        assert_eq!(Color::from_name("#D95319"), Some(Color(0xD9, 0x53, 0x19)));
        assert_eq!(Color::from_name("#f00"), Some(Color(255, 0, 0)));
        assert_eq!(Color::from_name("purple"), None);
        assert_eq!(
            Color::from_unit_rgb([0.0, 0.447, 0.741]),
            Some(Color(0, 114, 189))
        );
        assert_eq!(Color::from_unit_rgb([0.0, 1.5, 0.0]), None);
    }
}
