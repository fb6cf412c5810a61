//! Typed errors of the library. Input errors name the file (or flag), the field and the fix;
//! the binary turns them into exit code 2.

use std::fmt;

/// Bad input: a file or flag that cannot be used as given.
#[derive(Debug, Clone, PartialEq)]
pub struct InputError {
    /// The file path, bundled name (`bundled ship 'thesis'`) or flag (`--depth-m`).
    pub source: String,
    /// The field inside it (`particulars.lpp_m`), or empty for the whole file.
    pub field: String,
    /// What is wrong.
    pub problem: String,
    /// How to fix it.
    pub fix: String,
}

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.field.is_empty() {
            write!(f, "{}: {}", self.source, self.problem)?;
        } else {
            write!(
                f,
                "{}: field `{}`: {}",
                self.source, self.field, self.problem
            )?;
        }
        write!(f, "\n  fix: {}", self.fix)
    }
}

impl std::error::Error for InputError {}
impl std::error::Error for Divergence {}

impl InputError {
    /// A TOML parse or shape error, with the dotted field (`particulars.lpp_m`) and line.
    pub fn from_toml(text: &str, source: &str, e: &toml::de::Error, fix: &str) -> Self {
        let msg = e.message();
        let mut field = String::new();
        for pat in ["unknown field `", "missing field `"] {
            if let Some(i) = msg.find(pat) {
                let rest = &msg[i + pat.len()..];
                if let Some(j) = rest.find('`') {
                    field = rest[..j].to_string();
                }
            }
        }
        let mut at = String::new();
        if let Some(span) = e.span() {
            let pos = span.start.min(text.len());
            at = format!(" (line {})", text[..pos].lines().count().max(1));
            let table = text[..pos]
                .lines()
                .rev()
                .map(str::trim)
                .find(|l| l.starts_with('[') && l.ends_with(']'))
                .map(|l| l.trim_matches(|c| c == '[' || c == ']').trim().to_string());
            if let (Some(t), false) = (table, field.is_empty()) {
                field = format!("{t}.{field}");
            }
        }
        let problem = msg.split_whitespace().collect::<Vec<_>>().join(" ");
        Self::new(source, field, format!("{problem}{at}"), fix)
    }

    pub fn new(
        source: impl Into<String>,
        field: impl Into<String>,
        problem: impl Into<String>,
        fix: impl Into<String>,
    ) -> Self {
        Self {
            source: source.into(),
            field: field.into(),
            problem: problem.into(),
            fix: fix.into(),
        }
    }
}

/// A vessel whose state left the physical range: NaN, runaway speed or yaw rate.
#[derive(Debug, Clone, PartialEq)]
pub struct Divergence {
    pub vessel: String,
    pub time_s: f64,
    pub reason: String,
    pub state: String,
}

impl fmt::Display for Divergence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "vessel '{}' diverged at t = {:.2} s: {}; state {}",
            self.vessel, self.time_s, self.reason, self.state
        )
    }
}

#[derive(Debug, thiserror::Error)]
pub enum Error {
    #[error(transparent)]
    Input(#[from] InputError),
    #[error(transparent)]
    Diverged(#[from] Divergence),
    #[error("{context}: {source}")]
    Io {
        context: String,
        #[source]
        source: std::io::Error,
    },
}

impl Error {
    pub fn io(context: impl Into<String>, source: std::io::Error) -> Self {
        Error::Io {
            context: context.into(),
            source,
        }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Field checks shared by every file loader: finite, positive, in a range.
pub struct Checker<'a> {
    pub source: &'a str,
}

impl Checker<'_> {
    pub fn finite(&self, field: &str, v: f64) -> Result<f64, InputError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(InputError::new(
                self.source,
                field,
                format!("{v} is not a finite number"),
                "give a finite number (NaN and inf are not accepted)",
            ))
        }
    }
    pub fn positive(&self, field: &str, v: f64) -> Result<f64, InputError> {
        self.finite(field, v)?;
        if v > 0.0 {
            Ok(v)
        } else {
            Err(InputError::new(
                self.source,
                field,
                format!("{v} must be greater than zero"),
                "give a positive value in the unit named by the field",
            ))
        }
    }
    pub fn non_negative(&self, field: &str, v: f64) -> Result<f64, InputError> {
        self.finite(field, v)?;
        if v >= 0.0 {
            Ok(v)
        } else {
            Err(InputError::new(
                self.source,
                field,
                format!("{v} must not be negative"),
                "give zero or a positive value",
            ))
        }
    }
    pub fn within(&self, field: &str, v: f64, lo: f64, hi: f64) -> Result<f64, InputError> {
        self.finite(field, v)?;
        if (lo..=hi).contains(&v) {
            Ok(v)
        } else {
            Err(InputError::new(
                self.source,
                field,
                format!("{v} is outside the accepted range {lo} to {hi}"),
                format!("give a value between {lo} and {hi}"),
            ))
        }
    }
}
