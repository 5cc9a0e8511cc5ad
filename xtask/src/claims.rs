//! The claims table: one row per claim of the S1 finding, docs/conventions.md, computed, never typed; written as
//! `report.md` and `report.json`.

use anyhow::{Context, Result};
use serde::Serialize;
use std::fmt::Write as _;
use std::path::Path;

/// Whether a claim holds in our run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// Our numbers support the claim.
    Holds,
    /// Our numbers contradict it.
    DoesNotHold,
    /// The paper leaves out what is needed to reproduce its number; ours is given.
    NotReproducible,
}

impl Verdict {
    /// From a computed condition.
    pub fn from_bool(holds: bool) -> Self {
        if holds {
            Self::Holds
        } else {
            Self::DoesNotHold
        }
    }

    fn text(self) -> &'static str {
        match self {
            Self::Holds => "yes",
            Self::DoesNotHold => "**no**",
            Self::NotReproducible => "n/a (paper leaves a parameter out)",
        }
    }
}

/// A value a row compares: the paper's or ours, as data (report.json's `paper_value` and
/// `ours_value`).
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Value {
    /// A quantity (m, N, …) or a ratio.
    Number(f64),
    /// A count (points, reconfigurations, seeds).
    Count(usize),
    /// A set of labels (which cables), sorted.
    Set(Vec<String>),
    /// No value: the text says why (`"no number in the paper"`, …).
    Text(String),
}

impl Value {
    /// The placeholder of a row whose paper gives no number.
    pub fn no_number() -> Self {
        Self::Text("no number in the paper".into())
    }

    /// A set from labels (sorted, duplicates dropped).
    pub fn set<I: IntoIterator<Item = S>, S: Into<String>>(items: I) -> Self {
        let mut v: Vec<String> = items.into_iter().map(Into::into).collect();
        v.sort();
        v.dedup();
        Self::Set(v)
    }

    fn number(&self) -> Option<f64> {
        match *self {
            Self::Number(x) => Some(x),
            Self::Count(n) => Some(n as f64),
            _ => None,
        }
    }
}

/// JSON has no infinities: `+∞` is the string `"unbounded"` (the project's rule), `−∞` or
/// NaN the string `"none"` (no finite value); the verdict is computed before.
fn finite(v: Value) -> Value {
    match v {
        Value::Number(x) if x == f64::INFINITY => Value::Text("unbounded".into()),
        Value::Number(x) if !x.is_finite() => Value::Text("none".into()),
        v => v,
    }
}

/// A value as the console prints it: a number to 4 decimals, a count, `{a, b}`, or the text.
pub fn value_text(v: &Value) -> String {
    match v {
        Value::Number(x) => format!("{x:.4}"),
        Value::Count(n) => n.to_string(),
        Value::Set(s) => format!("{{{}}}", s.join(", ")),
        Value::Text(t) => t.clone(),
    }
}

/// How ours is compared with the paper's value (report.json's `comparison`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Comparison {
    /// The same count or set.
    Equal,
    /// A number within a relative tolerance (`0.05` = "within 5 %").
    Within(f64),
    /// Ours at most the paper's (a bound it states).
    AtMost,
    /// Ours at least the paper's.
    AtLeast,
    /// Nothing to compare: the row is informational.
    NoNumber,
}

impl Comparison {
    /// The comparison as report.json's text: `"equal"`, `"within 5 %"`, ….
    pub fn text(self) -> String {
        match self {
            Self::Equal => "equal".into(),
            Self::Within(r) => format!("within {} %", r * 100.0),
            Self::AtMost => "at most".into(),
            Self::AtLeast => "at least".into(),
            Self::NoNumber => "no number in the paper".into(),
        }
    }

    /// Whether `ours` meets the paper's value under this comparison (`None` when there is
    /// nothing to compare, or the values are of kinds it cannot compare).
    pub fn holds(self, paper: &Value, ours: &Value) -> Option<bool> {
        match (self, paper, ours) {
            (Self::NoNumber, ..) => None,
            (Self::Equal, Value::Set(a), Value::Set(b)) => Some(a == b),
            (Self::Equal, Value::Count(a), Value::Count(b)) => Some(a == b),
            (c, p, o) => {
                let (p, o) = (p.number()?, o.number()?);
                match c {
                    Self::Equal => Some(p == o),
                    Self::Within(r) => Some((o - p).abs() <= r * p.abs()),
                    Self::AtMost => Some(o <= p),
                    Self::AtLeast => Some(o >= p),
                    _ => None,
                }
            }
        }
    }
}

impl Serialize for Comparison {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.text())
    }
}

/// One row.
#[derive(Debug, Clone, Serialize)]
pub struct Claim {
    /// Scenario (`S1 as printed`, `S1 moved goal`, `S2`).
    pub scenario: String,
    /// Short identifier, stable across runs.
    pub id: String,
    /// What is claimed.
    pub claim: String,
    /// What the paper reports.
    pub paper: String,
    /// What we computed.
    pub ours: String,
    /// The paper's value as data, or `"no number in the paper"`.
    pub paper_value: Value,
    /// Ours as data.
    pub ours_value: Value,
    /// How the verdict compares them.
    pub comparison: Comparison,
    /// The verdict.
    pub holds: Verdict,
    /// Whether a verdict other than `holds` fails the reproduction (a claim [P1] expects
    /// to hold in our reading).
    pub must_hold: bool,
    /// Why, where the verdict needs a reason.
    pub note: String,
}

impl Claim {
    /// A row whose paper gives no number (`paper_value` "no number in the paper", ours as
    /// text): informational, its verdict `holds` reported but never failing the run; a
    /// row that must hold compares numbers ([`Claim::compared`]), or is marked with
    /// [`Claim::must_hold`] (a pipeline that did not run at all, or a computed yes/no the
    /// paper's reading requires, such as S2's non-empty CTFR).
    pub fn new(
        scenario: &str,
        id: &str,
        claim: &str,
        paper: &str,
        ours: String,
        holds: Verdict,
    ) -> Self {
        Self {
            scenario: scenario.into(),
            id: id.into(),
            claim: claim.into(),
            paper: paper.into(),
            ours_value: Value::Text(ours.clone()),
            ours,
            paper_value: Value::no_number(),
            comparison: Comparison::NoNumber,
            holds,
            must_hold: false,
            note: String::new(),
        }
    }

    /// A row whose verdict compares `ours_value` with the paper's `paper_value`: holds
    /// when `comparison` does; a row with [`Comparison::NoNumber`] is informational and
    /// not reproducible.
    #[allow(clippy::too_many_arguments)]
    pub fn compared(
        scenario: &str,
        id: &str,
        claim: &str,
        paper: &str,
        paper_value: Value,
        ours: String,
        ours_value: Value,
        comparison: Comparison,
    ) -> Self {
        let holds = match comparison.holds(&paper_value, &ours_value) {
            Some(b) => Verdict::from_bool(b),
            None => Verdict::NotReproducible,
        };
        let mut c = Self::new(scenario, id, claim, paper, ours, holds);
        c.paper_value = finite(paper_value);
        c.ours_value = finite(ours_value);
        c.comparison = comparison;
        c.must_hold = comparison != Comparison::NoNumber;
        c
    }

    /// Marks the claim as informational: reported, never failing the run.
    pub fn informational(mut self) -> Self {
        self.must_hold = false;
        self
    }

    /// Marks the claim as failing the run unless it holds.
    pub fn must_hold(mut self) -> Self {
        self.must_hold = true;
        self
    }

    /// Adds a note.
    pub fn note(mut self, note: impl Into<String>) -> Self {
        self.note = note.into();
        self
    }

    /// Whether this row fails the reproduction.
    pub fn fails(&self) -> bool {
        self.must_hold && self.holds != Verdict::Holds
    }
}

fn escape(s: &str) -> String {
    s.replace('|', "\\|").replace('\n', " ")
}

/// The claims as a Markdown table with a heading per scenario.
pub fn markdown(claims: &[Claim], figures: &[String]) -> String {
    let mut md = String::from(
        "# cdpr reproduction report\n\nGenerated by `cargo xtask reproduce`. Every value in the *ours* column is computed in this run.\n",
    );
    let mut scenario = "";
    for c in claims {
        if c.scenario != scenario {
            scenario = &c.scenario;
            let _ = write!(
                md,
                "\n## {scenario}\n\n| claim | paper | ours | comparison | holds | note |\n|---|---|---|---|---|---|\n"
            );
        }
        let holds = if c.must_hold || c.holds == Verdict::Holds {
            c.holds.text().to_string()
        } else {
            format!("{} (informational)", c.holds.text())
        };
        let _ = writeln!(
            md,
            "| {} | {} | {} | {} | {} | {} |",
            escape(&c.claim),
            escape(&c.paper),
            escape(&c.ours),
            escape(&c.comparison.text()),
            holds,
            escape(&c.note)
        );
    }
    if !figures.is_empty() {
        md.push_str("\n## Figures\n\n");
        for f in figures {
            let _ = writeln!(md, "- [{f}]({f})");
        }
    }
    md
}

/// Writes `report.md` and `report.json` into `dir`.
pub fn write_reports(
    dir: &Path,
    claims: &[Claim],
    figures: &[String],
    tables: serde_json::Value,
) -> Result<()> {
    let md = dir.join("report.md");
    std::fs::write(&md, markdown(claims, figures)).with_context(|| md.display().to_string())?;
    let json = serde_json::json!({
        "claims": claims,
        "figures": figures,
        "tables": tables,
        "failed": claims.iter().filter(|c| c.fails()).map(|c| c.id.clone()).collect::<Vec<_>>(),
    });
    let file = dir.join("report.json");
    std::fs::write(&file, serde_json::to_string_pretty(&json)?)
        .with_context(|| file.display().to_string())?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_must_hold_rows_fail() {
        let ok = Claim::new("S", "a", "c", "p", "o".into(), Verdict::Holds).must_hold();
        let bad = Claim::new("S", "b", "c", "p", "o".into(), Verdict::DoesNotHold).must_hold();
        let info = bad.clone().informational();
        assert!(!ok.fails() && bad.fails() && !info.fails());
        let md = markdown(&[ok, bad, info], &[]);
        assert_eq!(
            md.matches("\n| c | p | o | no number in the paper |")
                .count(),
            3
        );
        assert!(md.contains("**no** (informational)"));
    }

    #[test]
    fn the_verdict_is_the_comparison() {
        let row = |paper: Value, ours: Value, c: Comparison| {
            Claim::compared("S", "x", "c", "p", paper, "o".into(), ours, c).holds
        };
        let s12 = || Value::set(["cable 2", "cable 1"]);
        assert_eq!(
            row(s12(), Value::set(["cable 1", "cable 2"]), Comparison::Equal),
            Verdict::Holds
        );
        assert_eq!(
            row(s12(), Value::set(["cable 1"]), Comparison::Equal),
            Verdict::DoesNotHold
        );
        assert_eq!(
            row(
                Value::Number(1.0),
                Value::Number(1.04),
                Comparison::Within(0.05)
            ),
            Verdict::Holds
        );
        assert_eq!(
            row(
                Value::Number(1.0),
                Value::Number(1.06),
                Comparison::Within(0.05)
            ),
            Verdict::DoesNotHold
        );
        assert_eq!(
            row(Value::Count(1), Value::Count(28), Comparison::Equal),
            Verdict::DoesNotHold
        );
        assert_eq!(
            row(Value::Number(0.02), Value::Number(-0.1), Comparison::AtMost),
            Verdict::Holds
        );
        let info = Claim::compared(
            "S",
            "x",
            "c",
            "p",
            Value::no_number(),
            "o".into(),
            Value::Count(3),
            Comparison::NoNumber,
        );
        assert_eq!(info.holds, Verdict::NotReproducible);
        assert!(!info.fails());
        let json = serde_json::to_value(&info).unwrap();
        assert_eq!(json["paper_value"], "no number in the paper");
        assert_eq!(json["ours_value"], 3);
        assert_eq!(Comparison::Within(0.05).text(), "within 5 %");
    }
}
