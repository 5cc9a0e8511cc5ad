//! Writing a subcommand's outcome: the one place that enforces the output rule (no NaN,
//! no ±inf, no `null` in any output; a value that does not apply is absent, an unbounded
//! one is the string `"unbounded"`) and that turns a closed or full stdout into a quiet
//! exit instead of a panic.

use serde_json::Value;
use std::io::Write;

/// The JSON path of the first `null` in `value` (serde_json writes NaN and ±inf as
/// `null`, so a `null` is either a non-finite number or an absent value not omitted).
pub fn first_null(value: &Value) -> Option<String> {
    fn walk(v: &Value, path: &mut String) -> bool {
        match v {
            Value::Null => true,
            Value::Array(a) => a.iter().enumerate().any(|(i, x)| {
                let len = path.len();
                path.push_str(&format!("[{i}]"));
                let found = walk(x, path);
                if !found {
                    path.truncate(len);
                }
                found
            }),
            Value::Object(o) => o.iter().any(|(k, x)| {
                let len = path.len();
                if !path.is_empty() {
                    path.push('.');
                }
                path.push_str(k);
                let found = walk(x, path);
                if !found {
                    path.truncate(len);
                }
                found
            }),
            _ => false,
        }
    }
    let mut path = String::new();
    walk(value, &mut path).then(|| {
        if path.is_empty() {
            "(the document)".into()
        } else {
            path
        }
    })
}

/// Writes `text` to stdout and flushes it; `Err` when stdout is closed or full.
pub fn write_stdout(text: &str) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    out.write_all(text.as_bytes())?;
    out.flush()
}

/// Writes `text` to stderr, ignoring a failure (there is nowhere left to report it).
pub fn write_stderr(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

#[cfg(test)]
mod tests {
    use super::first_null;
    use serde_json::json;

    #[test]
    fn the_first_null_is_found_with_its_path() {
        assert_eq!(first_null(&json!({"a": [1.0, 2.0], "b": "x"})), None);
        let nan = json!({"a": {"b": [0.0, f64::NAN]}});
        assert_eq!(first_null(&nan).as_deref(), Some("a.b[1]"));
        assert_eq!(
            first_null(&json!(f64::INFINITY)).as_deref(),
            Some("(the document)")
        );
    }
}
