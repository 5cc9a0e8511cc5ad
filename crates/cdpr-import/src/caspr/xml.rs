//! Reading CASPR's XML: parsing with positions, and the element, attribute and number
//! look-ups every part of the importer shares, each failing with the place at fault.

use crate::error::{ImportError, Input, Place};
use roxmltree::{Document, Node, ParsingOptions};

/// Parses `text` as the XML of `input`. CASPR's files start with a `<!DOCTYPE ... SYSTEM
/// "...">` line pointing into CASPR's own tree; the DTD is allowed but never loaded.
pub(crate) fn parse(text: &str, input: Input) -> Result<Document<'_>, ImportError> {
    let options = ParsingOptions {
        allow_dtd: true,
        ..ParsingOptions::default()
    };
    Document::parse_with_options(text, options).map_err(|e| {
        use roxmltree::Error as E;
        // These carry no position: the text ended before the document did.
        let at_end = matches!(e, E::UnexpectedEndOfStream | E::UnclosedRootNode);
        let (line, column) = if at_end {
            end_of(text)
        } else {
            (e.pos().row, e.pos().col)
        };
        let message = if at_end {
            format!("{e} (the file ends before its root element is closed: truncated?)")
        } else {
            e.to_string()
        };
        ImportError::Malformed {
            place: Place {
                input,
                file: None,
                line,
                column,
            },
            message,
        }
    })
}

/// The line and column just past the last character of `text`.
fn end_of(text: &str) -> (u32, u32) {
    let line = text.lines().count().max(1);
    let last = if text.ends_with('\n') {
        ""
    } else {
        text.lines().last().unwrap_or("")
    };
    let line = if text.ends_with('\n') { line + 1 } else { line };
    (
        u32::try_from(line).unwrap_or(u32::MAX),
        u32::try_from(last.chars().count() + 1).unwrap_or(u32::MAX),
    )
}

/// One parsed input and its name, for places in errors.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Xml<'d, 'i> {
    pub doc: &'d Document<'i>,
    pub input: Input,
}

impl<'d, 'i> Xml<'d, 'i> {
    /// The place of byte offset `pos`.
    fn place_at(&self, pos: usize) -> Place {
        let p = self.doc.text_pos_at(pos);
        Place {
            input: self.input,
            file: None,
            line: p.row,
            column: p.col,
        }
    }

    /// Where `node` starts.
    pub fn place(&self, node: Node<'_, '_>) -> Place {
        self.place_at(node.range().start)
    }

    /// Where attribute `name` of `node` starts (the node's start when it has none).
    pub fn attribute_place(&self, node: Node<'_, '_>, name: &str) -> Place {
        match node.attribute_node(name) {
            Some(a) => self.place_at(a.range().start),
            None => self.place(node),
        }
    }

    /// An [`ImportError::Invalid`] about `node`.
    pub fn invalid(&self, node: Node<'_, '_>, message: impl Into<String>) -> ImportError {
        ImportError::Invalid {
            place: self.place(node),
            element: node.tag_name().name().to_owned(),
            message: message.into(),
        }
    }

    /// An [`ImportError::Unsupported`] about `node`.
    pub fn unsupported(&self, node: Node<'_, '_>, reason: impl Into<String>) -> ImportError {
        ImportError::Unsupported {
            place: self.place(node),
            element: node.tag_name().name().to_owned(),
            reason: reason.into(),
        }
    }

    /// The root element, which must be `<name>`.
    pub fn root(&self, name: &str) -> Result<Node<'d, 'i>, ImportError> {
        let root = self.doc.root_element();
        if root.tag_name().name() == name {
            Ok(root)
        } else {
            Err(self.invalid(
                root,
                format!(
                    "expected the root element <{name}> of a CASPR {} file",
                    self.input.name()
                ),
            ))
        }
    }

    /// The child elements of `node`.
    pub fn elements(node: Node<'d, 'i>) -> impl Iterator<Item = Node<'d, 'i>> {
        node.children().filter(Node::is_element)
    }

    /// The first child element `<name>` of `node`, if any.
    pub fn child(node: Node<'d, 'i>, name: &str) -> Option<Node<'d, 'i>> {
        Self::elements(node).find(|c| c.tag_name().name() == name)
    }

    /// The child element `<name>` of `node`, which must exist.
    pub fn required_child(
        &self,
        node: Node<'d, 'i>,
        name: &str,
    ) -> Result<Node<'d, 'i>, ImportError> {
        Self::child(node, name).ok_or_else(|| self.invalid(node, format!("missing <{name}>")))
    }

    /// Attribute `name` of `node`, which must exist.
    pub fn required_attribute(
        &self,
        node: Node<'d, 'i>,
        name: &str,
    ) -> Result<&'d str, ImportError> {
        node.attribute(name)
            .ok_or_else(|| self.invalid(node, format!("missing attribute `{name}`")))
    }

    /// Whitespace-separated numbers, exactly `expected` of them when given, finite unless
    /// `infinity_allowed` (for bounds: `inf`, `-Inf`); `what` names them in errors
    /// (`<location>`, `attribute q_initial`), `at` is the element.
    pub fn numbers(
        &self,
        text: &str,
        expected: Option<usize>,
        (what, infinity_allowed): (&str, bool),
        at: Node<'_, '_>,
        place: Place,
    ) -> Result<Vec<f64>, ImportError> {
        let invalid = |message: String| ImportError::Invalid {
            place: place.clone(),
            element: at.tag_name().name().to_owned(),
            message,
        };
        let mut values = Vec::new();
        for (i, word) in text.split_whitespace().enumerate() {
            let v: f64 = word.parse().map_err(|_| {
                invalid(format!("{what}: entry {} `{word}` is not a number", i + 1))
            })?;
            if v.is_nan() || (v.is_infinite() && !infinity_allowed) {
                return Err(invalid(format!(
                    "{what}: entry {} `{word}` is not finite",
                    i + 1
                )));
            }
            values.push(v);
        }
        if let Some(n) = expected {
            if values.len() != n {
                return Err(invalid(format!(
                    "{what}: expected {n} numbers, got {} (`{}`)",
                    values.len(),
                    text.trim()
                )));
            }
        }
        Ok(values)
    }

    /// The numbers inside element `node`.
    pub fn element_numbers(
        &self,
        node: Node<'_, '_>,
        expected: usize,
    ) -> Result<Vec<f64>, ImportError> {
        let what = format!("<{}>", node.tag_name().name());
        self.numbers(
            node.text().unwrap_or(""),
            Some(expected),
            (&what, false),
            node,
            self.place(node),
        )
    }

    /// The one number inside the child `<name>` of `node`.
    pub fn child_number(&self, node: Node<'d, 'i>, name: &str) -> Result<f64, ImportError> {
        let child = self.required_child(node, name)?;
        Ok(self.element_numbers(child, 1)?[0])
    }

    /// The three numbers inside the child `<name>` of `node`.
    pub fn child_vector(
        &self,
        node: Node<'d, 'i>,
        name: &str,
    ) -> Result<nalgebra::Vector3<f64>, ImportError> {
        let child = self.required_child(node, name)?;
        let v = self.element_numbers(child, 3)?;
        Ok(nalgebra::Vector3::new(v[0], v[1], v[2]))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_end_of_a_text_is_past_its_last_character() {
        assert_eq!(end_of("<a>\n<b>"), (2, 4));
        assert_eq!(end_of("<a>\n"), (2, 1));
        assert_eq!(end_of(""), (1, 1));
    }

    #[test]
    fn a_truncated_document_is_reported_at_its_end() {
        let err = parse("<cables>\n  <cable_set id=\"a\">\n", Input::Cables).unwrap_err();
        let place = err.place().unwrap();
        assert_eq!((place.line, place.column), (3, 1), "{err}");
        assert!(err.to_string().contains("truncated"), "{err}");
    }

    #[test]
    fn numbers_name_the_entry_at_fault() {
        let doc = parse("<a>1 2 x</a>", Input::Bodies).unwrap();
        let xml = Xml {
            doc: &doc,
            input: Input::Bodies,
        };
        let root = doc.root_element();
        let err = xml.element_numbers(root, 3).unwrap_err();
        assert!(err.to_string().contains("entry 3 `x`"), "{err}");
        let doc = parse("<a>1 2</a>", Input::Bodies).unwrap();
        let xml = Xml {
            doc: &doc,
            input: Input::Bodies,
        };
        let err = xml.element_numbers(doc.root_element(), 3).unwrap_err();
        assert!(
            err.to_string().contains("expected 3 numbers, got 2"),
            "{err}"
        );
        let doc = parse("<a>1 inf 2</a>", Input::Bodies).unwrap();
        let xml = Xml {
            doc: &doc,
            input: Input::Bodies,
        };
        let err = xml.element_numbers(doc.root_element(), 3).unwrap_err();
        assert!(err.to_string().contains("not finite"), "{err}");
    }
}
