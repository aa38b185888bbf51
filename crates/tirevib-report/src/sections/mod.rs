//! One file per model: each turns a tyre's model section into tables and figures, writing the
//! numbers behind every figure as CSV and JSON.

pub mod belt;
pub mod fe;
pub mod ring;
pub mod rolling;
pub mod shell;

use super::html::{Block, Figure, Table};
use super::Ctx;

/// Write an SVG figure and return its page block.
pub fn svg_figure(
    ctx: &mut Ctx,
    name: &str,
    svg: &str,
    caption: &str,
    data: Vec<(String, String)>,
) -> crate::Result<Block> {
    let src = ctx.write(&format!("{name}.svg"), svg.as_bytes())?;
    Ok(Block::Figure(Figure {
        src,
        alt: caption.to_string(),
        caption: caption.to_string(),
        data,
    }))
}

/// Write a PNG figure and return its page block.
pub fn png_figure(
    ctx: &mut Ctx,
    name: &str,
    png: &[u8],
    caption: &str,
    data: Vec<(String, String)>,
) -> crate::Result<Block> {
    let src = ctx.write(&format!("{name}.png"), png)?;
    Ok(Block::Figure(Figure {
        src,
        alt: caption.to_string(),
        caption: caption.to_string(),
        data,
    }))
}

/// A table block.
pub fn table(caption: &str, header: &[&str], rows: Vec<Vec<String>>, data: Vec<(String, String)>) -> Block {
    Block::Table(Table {
        caption: caption.to_string(),
        header: header.iter().map(|s| s.to_string()).collect(),
        rows,
        data,
    })
}
