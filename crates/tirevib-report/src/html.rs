//! The self-contained HTML page: inline CSS, no script, no external URL, relative links only.

/// A piece of a section.
#[derive(Debug, Clone, PartialEq)]
pub enum Block {
    /// A paragraph of plain text (escaped).
    Text(String),
    /// A table with a caption and links to its CSV/JSON.
    Table(Table),
    /// A figure: an image with a caption and links to the data behind it.
    Figure(Figure),
}

/// A table of text cells.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub caption: String,
    pub header: Vec<String>,
    pub rows: Vec<Vec<String>>,
    /// (label, relative path) of the files with the same numbers.
    pub data: Vec<(String, String)>,
}

/// An image (SVG or PNG, relative path) and the data files behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    pub src: String,
    pub alt: String,
    pub caption: String,
    pub data: Vec<(String, String)>,
}

/// One model section of one tyre.
#[derive(Debug, Clone, PartialEq)]
pub struct Section {
    /// Anchor id (unique on the page).
    pub id: String,
    pub title: String,
    pub blocks: Vec<Block>,
}

/// The page for one tyre: header, inputs table, model sections.
#[derive(Debug, Clone, PartialEq)]
pub struct TyrePart {
    pub id: String,
    pub name: String,
    pub origin: String,
    pub description: Option<String>,
    pub inputs: Table,
    pub sections: Vec<Section>,
}

/// Escape text for HTML element content and attribute values.
pub fn escape(s: &str) -> String {
    let mut o = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => o.push_str("&amp;"),
            '<' => o.push_str("&lt;"),
            '>' => o.push_str("&gt;"),
            '"' => o.push_str("&quot;"),
            '\'' => o.push_str("&#39;"),
            _ => o.push(c),
        }
    }
    o
}

const CSS: &str = r#"
body{font-family:"DejaVu Sans",Verdana,"Segoe UI",Arial,sans-serif;margin:0;color:#222;background:#fafafa;line-height:1.45}
header.top{background:#1f3b57;color:#fff;padding:18px 28px}
header.top h1{margin:0 0 4px 0;font-size:26px}
header.top p{margin:0;opacity:.85}
nav{padding:8px 28px;background:#e8eef4;font-size:14px}
nav a{margin-right:14px;color:#1f3b57}
main{padding:8px 28px 40px 28px;max-width:1280px}
section.tyre{background:#fff;border:1px solid #ddd;border-radius:6px;padding:10px 22px;margin:22px 0}
section.model{border-top:2px solid #1f3b57;margin-top:22px}
h2{color:#1f3b57;margin:10px 0}
h3{color:#1f3b57;margin:16px 0 8px 0}
table{border-collapse:collapse;margin:8px 0 4px 0;font-size:13px}
caption{text-align:left;font-weight:bold;padding:4px 0;font-size:14px}
th,td{border:1px solid #ccc;padding:3px 8px;text-align:right}
th{background:#eef2f6}
td.l,th.l{text-align:left}
tbody tr:nth-child(even){background:#f7f9fb}
figure{margin:14px 0;display:inline-block;vertical-align:top;max-width:100%}
figure img{max-width:100%;height:auto;border:1px solid #ddd;background:#fff}
figcaption{font-size:13px;max-width:900px;color:#333}
.data{font-size:12px;color:#555}
.data a{color:#1f5f9f}
p.desc{font-size:13px;color:#444;white-space:pre-wrap}
footer{font-size:12px;color:#666;padding:10px 28px}
"#;

fn links(data: &[(String, String)]) -> String {
    if data.is_empty() {
        return String::new();
    }
    let l: Vec<String> = data
        .iter()
        .map(|(label, href)| format!("<a href=\"{}\">{}</a>", escape(href), escape(label)))
        .collect();
    format!("<div class=\"data\">data: {}</div>", l.join(" · "))
}

fn table_html(t: &Table) -> String {
    let mut o = String::from("<table>");
    o.push_str(&format!("<caption>{}</caption><thead><tr>", escape(&t.caption)));
    for h in &t.header {
        o.push_str(&format!("<th>{}</th>", escape(h)));
    }
    o.push_str("</tr></thead><tbody>");
    for r in &t.rows {
        o.push_str("<tr>");
        for c in r {
            // Text cells are left-aligned, numbers right-aligned.
            let numeric = c.parse::<f64>().is_ok();
            if numeric {
                o.push_str(&format!("<td>{}</td>", escape(c)));
            } else {
                o.push_str(&format!("<td class=\"l\">{}</td>", escape(c)));
            }
        }
        o.push_str("</tr>");
    }
    o.push_str("</tbody></table>");
    o.push_str(&links(&t.data));
    o
}

fn block_html(b: &Block) -> String {
    match b {
        Block::Text(t) => format!("<p>{}</p>", escape(t)),
        Block::Table(t) => format!("<div>{}</div>", table_html(t)),
        Block::Figure(f) => format!(
            "<figure><img src=\"{}\" alt=\"{}\"><figcaption>{}{}</figcaption></figure>",
            escape(&f.src),
            escape(&f.alt),
            escape(&f.caption),
            links(&f.data)
        ),
    }
}

/// Render the whole page.
pub fn page(parts: &[TyrePart], extra: &[Section], health: &[String], footer: &str) -> String {
    let mut o = String::new();
    o.push_str("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">");
    o.push_str("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">");
    o.push_str("<title>tirevib report</title><style>");
    o.push_str(CSS);
    o.push_str("</style></head><body>\n<header class=\"top\"><h1>tirevib report</h1><p>");
    let names: Vec<String> = parts.iter().map(|p| escape(&p.name)).collect();
    o.push_str(&names.join(" · "));
    o.push_str("</p></header>\n<nav>");
    for p in parts {
        o.push_str(&format!("<a href=\"#{}\">{}</a>", escape(&p.id), escape(&p.name)));
        for s in &p.sections {
            o.push_str(&format!("<a href=\"#{}\">{}</a>", escape(&s.id), escape(&s.title)));
        }
    }
    for s in extra {
        o.push_str(&format!("<a href=\"#{}\">{}</a>", escape(&s.id), escape(&s.title)));
    }
    o.push_str("</nav>\n<main>\n");
    o.push_str(&health_html(health));
    for p in parts {
        o.push_str(&format!(
            "<section class=\"tyre\" id=\"{}\"><h2>{}</h2><p class=\"data\">source: {}</p>",
            escape(&p.id),
            escape(&p.name),
            escape(&p.origin)
        ));
        if let Some(d) = &p.description {
            o.push_str(&format!("<p class=\"desc\">{}</p>", escape(d)));
        }
        o.push_str(&table_html(&p.inputs));
        for s in &p.sections {
            section_html(&mut o, s, "model", "h3");
        }
        o.push_str("</section>\n");
    }
    for s in extra {
        section_html(&mut o, s, "tyre", "h2");
    }
    o.push_str(&format!("</main><footer>{}</footer></body></html>\n", escape(footer)));
    o
}

/// The "Numerical health" list: every warning of the report's results, or a line saying
/// there are none (README "Numerical health"), and a link to `warnings.json`.
fn health_html(health: &[String]) -> String {
    let mut o = String::from("<section class=\"health\" id=\"numerical-health\"><h2>Numerical health</h2>");
    if health.is_empty() {
        o.push_str("<p>No warnings: every result passed its numerical checks (root refinement, residuals, conditioning, cancellation).</p>");
    } else {
        o.push_str(&format!(
            "<p>{} result(s) may have fewer than 6 significant digits or were not determined:</p><ul>",
            health.len()
        ));
        for h in health {
            o.push_str(&format!("<li>{}</li>", escape(h)));
        }
        o.push_str("</ul>");
    }
    o.push_str(&format!(
        "<p class=\"data\">The same list, machine-readable, with each warning's quantity and equivalent command: <a href=\"{}\">{}</a></p>",
        crate::WARNINGS_FILE,
        crate::WARNINGS_FILE
    ));
    o.push_str("</section>\n");
    o
}

/// One section: its heading and blocks, as `<section class="{class}">` with a `<{heading}>`.
fn section_html(o: &mut String, s: &Section, class: &str, heading: &str) {
    o.push_str(&format!(
        "<section class=\"{class}\" id=\"{}\"><{heading}>{}</{heading}>",
        escape(&s.id),
        escape(&s.title)
    ));
    for b in &s.blocks {
        o.push_str(&block_html(b));
        o.push('\n');
    }
    o.push_str("</section>\n");
}

/// Every `src="…"` and `href="…"` target of a page (anchors `#…` excluded).
pub fn references(html: &str) -> Vec<String> {
    let mut out = Vec::new();
    for attr in ["src=\"", "href=\""] {
        let mut rest = html;
        while let Some(i) = rest.find(attr) {
            rest = &rest[i + attr.len()..];
            if let Some(j) = rest.find('"') {
                let target = &rest[..j];
                if !target.starts_with('#') {
                    out.push(target.replace("&amp;", "&"));
                }
                rest = &rest[j..];
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn escapes_and_collects_references() {
        assert_eq!(escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
        let part = TyrePart {
            id: "t".into(),
            name: "T <1>".into(),
            origin: "preset x".into(),
            description: None,
            inputs: Table {
                caption: "inputs".into(),
                header: vec!["key".into()],
                rows: vec![vec!["a".into()], vec!["1.5".into()]],
                data: vec![("CSV".into(), "t/inputs.csv".into())],
            },
            sections: vec![Section {
                id: "t-ring".into(),
                title: "ring".into(),
                blocks: vec![Block::Figure(Figure {
                    src: "t/a.svg".into(),
                    alt: "a".into(),
                    caption: "c".into(),
                    data: vec![("JSON".into(), "t/a.json".into())],
                })],
            }],
        };
        let html = page(&[part], &[], &[], "f");
        assert!(html.contains("T &lt;1&gt;") && html.contains("<td>1.5</td>") && html.contains("class=\"l\">a<"));
        assert_eq!(
            references(&html),
            vec!["t/a.svg", "warnings.json", "t/inputs.csv", "t/a.json"]
        );
    }
}
