//! A small element tree over quick-xml (names without namespace prefixes), the writer's
//! escaping (quick-xml's) and its number format (the results').

use quick_xml::events::Event;

/// One element: local name, attributes (local names), children, text.
#[derive(Clone, Debug, Default)]
pub struct Node {
    pub name: String,
    pub attrs: Vec<(String, String)>,
    pub children: Vec<Node>,
    pub text: String,
}

/// Elements deeper than this are refused (a hostile file cannot exhaust the stack).
const MAX_DEPTH: usize = 64;

fn local(name: &str) -> String {
    name.rsplit(':').next().unwrap_or_default().to_string()
}

impl Node {
    pub fn attr(&self, name: &str) -> Option<&str> {
        self.attrs.iter().find(|(k, _)| k == name).map(|(_, v)| v.as_str())
    }

    pub fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }

    pub fn all<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    /// Parse a document; the root element.
    pub fn parse(text: &str) -> Result<Node, String> {
        let mut reader = quick_xml::Reader::from_str(text);
        let mut stack: Vec<Node> = Vec::new();
        let open = |e: &quick_xml::events::BytesStart<'_>| -> Result<Node, String> {
            let mut attrs = Vec::new();
            for a in e.attributes() {
                let a = a.map_err(|x| format!("bad attribute: {x}"))?;
                let v = a.normalized_value(quick_xml::XmlVersion::Implicit1_0).map_err(|x| format!("bad attribute value: {x}"))?;
                attrs.push((local(a.key.0), v.into_owned()));
            }
            Ok(Node { name: local(e.name().0), attrs, ..Node::default() })
        };
        loop {
            let ev = reader.read_event().map_err(|e| format!("not well-formed XML: {e}"))?;
            match ev {
                Event::Start(e) => {
                    if stack.len() >= MAX_DEPTH {
                        return Err(format!("elements nested deeper than {MAX_DEPTH}"));
                    }
                    stack.push(open(&e)?);
                }
                Event::Empty(e) => {
                    let n = open(&e)?;
                    match stack.last_mut() {
                        Some(p) => p.children.push(n),
                        None => return Ok(n),
                    }
                }
                Event::End(_) => {
                    let n = stack.pop().ok_or("an end tag without a start")?;
                    match stack.last_mut() {
                        Some(p) => p.children.push(n),
                        None => return Ok(n),
                    }
                }
                Event::Text(t) => {
                    if let Some(p) = stack.last_mut() {
                        p.text.push_str(&t.xml_content(quick_xml::XmlVersion::Implicit1_0));
                    }
                }
                Event::CData(t) => {
                    if let Some(p) = stack.last_mut() {
                        p.text.push_str(&t.xml_content(quick_xml::XmlVersion::Implicit1_0));
                    }
                }
                Event::GeneralRef(r) => {
                    if let Some(p) = stack.last_mut() {
                        let c = match r.resolve_char_ref().map_err(|e| format!("bad character reference: {e}"))? {
                            Some(c) => c,
                            None => match &*r.xml_content(quick_xml::XmlVersion::Implicit1_0) {
                                "lt" => '<',
                                "gt" => '>',
                                "amp" => '&',
                                "quot" => '"',
                                "apos" => '\'',
                                other => return Err(format!("unknown entity '&{other};'")),
                            },
                        };
                        p.text.push(c);
                    }
                }
                Event::Eof => return Err("no root element".into()),
                _ => {}
            }
        }
    }
}

/// Escape for an attribute value or text (quick-xml's: `& < > " '`).
pub fn esc(s: &str) -> String {
    quick_xml::escape::escape(s).into_owned()
}

/// A real as `xs:double` text that reads back to the same bits: the results' shortest
/// round-trip form ([`crate::results::number`]).
pub fn real(x: f64) -> String {
    let mut s = String::new();
    crate::results::number(x, &mut s);
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reals_round_trip_and_names_lose_their_prefix() {
        for x in [0.0, -0.0, 1.0, 0.1, 4.765716, 1e300, -1e300, 1e-9, 2.0f64.sqrt(), f64::MIN_POSITIVE, 123456789012345680.0] {
            assert_eq!(real(x).parse::<f64>().unwrap().to_bits(), x.to_bits(), "{x}");
        }
        let n = Node::parse(r#"<a:Root xmlns:a="u" a:k="1 &amp; 2"><a:Kid>t&lt;</a:Kid><Kid/></a:Root>"#).unwrap();
        assert_eq!(n.name, "Root");
        assert_eq!(n.attr("k"), Some("1 & 2"));
        assert_eq!(n.all("Kid").count(), 2);
        assert_eq!(n.child("Kid").unwrap().text, "t<");
        assert_eq!(esc("a<\"b\"&'"), "a&lt;&quot;b&quot;&amp;&apos;");
    }

    #[test]
    fn deep_or_broken_documents_are_refused() {
        let deep = "<a>".repeat(100) + &"</a>".repeat(100);
        assert!(Node::parse(&deep).unwrap_err().contains("deeper"));
        assert!(Node::parse("<a><b></a>").is_err());
        assert!(Node::parse("").is_err());
    }
}
