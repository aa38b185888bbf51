//! The font embedded in every SVG, cut down to the glyphs that SVG uses.
//!
//! An SVG shown as an `<img>` may not load other files, so each SVG carries its font as a
//! `data:` URI. The whole DejaVu Sans is ≈ 1 MB of base64; [`subset_woff`] keeps the outlines
//! of the glyphs the text needs (plus their composite components, the Latin ligatures the
//! browser substitutes, U+FB00–FB06, and the letters of each script used, on which FreeType's
//! auto-hinter measures that script's alignment zones) and empties all others, **keeping every glyph id**. So the
//! cmap, kerning (`kern`, `GPOS`), substitution (`GSUB`), metrics (`hmtx`) and hinting tables
//! stay valid unchanged, and the browser shapes and draws the text exactly as with the whole
//! font; only the PostScript glyph names (`post` version 2, not used for drawing) are dropped
//! (version 3). The result is packed as WOFF 1.0 (each table zlib-compressed), which turns
//! the long runs of empty `loca` entries into a few bytes: ≈ 40 KB per figure instead of 760 KB.
//!
//! Glyph-id-preserving subsetting is done here rather than with a renumbering subsetter
//! (allsorts, subsetter), because those drop `GSUB`, `GPOS` and `kern`: Chromium then draws
//! "fi"/"ffl" without ligatures and "AV"/"To" without kerning, i.e. not identical.

use flate2::write::ZlibEncoder;
use flate2::Compression;
use std::collections::{BTreeSet, HashMap};
use std::io::Write;
use std::sync::{Arc, Mutex, OnceLock};

fn u16_at(d: &[u8], o: usize) -> Option<u16> {
    Some(u16::from_be_bytes(d.get(o..o + 2)?.try_into().ok()?))
}

fn u32_at(d: &[u8], o: usize) -> Option<u32> {
    Some(u32::from_be_bytes(d.get(o..o + 4)?.try_into().ok()?))
}

/// OpenType table checksum: the sum of big-endian u32 words, zero-padded.
fn checksum(d: &[u8]) -> u32 {
    d.chunks(4).fold(0u32, |s, c| {
        let mut w = [0u8; 4];
        w[..c.len()].copy_from_slice(c);
        s.wrapping_add(u32::from_be_bytes(w))
    })
}

/// Glyph ids referenced by a composite glyph (empty for a simple glyph).
fn components(glyph: &[u8]) -> Vec<u16> {
    let mut out = Vec::new();
    if glyph.len() < 10 || i16::from_be_bytes([glyph[0], glyph[1]]) >= 0 {
        return out;
    }
    let mut o = 10;
    while let (Some(flags), Some(id)) = (u16_at(glyph, o), u16_at(glyph, o + 2)) {
        out.push(id);
        o += 4 + if flags & 0x0001 != 0 { 4 } else { 2 };
        o += if flags & 0x0008 != 0 {
            2
        } else if flags & 0x0040 != 0 {
            4
        } else if flags & 0x0080 != 0 {
            8
        } else {
            0
        };
        if flags & 0x0020 == 0 {
            break;
        }
    }
    out
}

/// The font as a TrueType (sfnt) file keeping only the outlines of the glyphs of `text`'s
/// characters (glyph ids unchanged, see the module documentation). `None` if `font` is not a
/// TrueType font with `glyf` outlines.
pub fn subset_sfnt(font: &[u8], text: &str) -> Option<Vec<u8>> {
    let face = ttf_parser::Face::parse(font, 0).ok()?;
    let raw = face.raw_face();
    let head = raw.table(ttf_parser::Tag::from_bytes(b"head"))?;
    let loca = raw.table(ttf_parser::Tag::from_bytes(b"loca"))?;
    let glyf = raw.table(ttf_parser::Tag::from_bytes(b"glyf"))?;
    let n_glyphs = usize::from(face.number_of_glyphs());
    let long = u16_at(head, 50)? == 1;
    let offset = |i: usize| -> Option<usize> {
        if long {
            u32_at(loca, 4 * i).map(|v| v as usize)
        } else {
            u16_at(loca, 2 * i).map(|v| 2 * v as usize)
        }
    };
    let glyph = |i: usize| -> Option<&[u8]> { glyf.get(offset(i)?..offset(i + 1)?) };

    // Glyphs to keep: .notdef, the characters of the text, the ligatures a browser may
    // substitute for them, and every component of a kept composite glyph.
    let mut chars: BTreeSet<char> = text.chars().collect();
    if chars.contains(&'f') {
        chars.extend('\u{FB00}'..='\u{FB06}');
    }
    // FreeType's auto-hinter (Chromium on Linux) measures the blue zones and stem widths of a
    // script on reference letters of that script ("THEZOCQS", "xzroesc", "ΓΒΕΖΘΟΩ", …):
    // without their outlines it would place the other glyphs differently. Keep the letters of
    // every script the text uses (ASCII always: digits and symbols are hinted as Latin).
    chars.extend(' '..='~');
    let uses = |lo: u32, hi: u32| text.chars().any(|c| (lo..=hi).contains(&(c as u32)));
    if uses(0x370, 0x3FF) || uses(0x1F00, 0x1FFF) {
        chars.extend('\u{391}'..='\u{3C9}');
    }
    // Superscript and subscript figures and letters are hinted as their own style.
    let scripts = |c: char| matches!(c as u32, 0xB2 | 0xB3 | 0xB9 | 0x2B0..=0x2FF | 0x1D2C..=0x1DBF | 0x2070..=0x209F);
    if text.chars().any(scripts) {
        chars.extend(['\u{B2}', '\u{B3}', '\u{B9}']);
        chars.extend(
            ('\u{2B0}'..='\u{2FF}')
                .chain('\u{1D2C}'..='\u{1DBF}')
                .chain('\u{2070}'..='\u{209F}'),
        );
    }
    if uses(0x400, 0x4FF) {
        chars.extend('\u{410}'..='\u{44F}');
    }
    let mut keep: BTreeSet<u16> = [0u16].into();
    let mut todo: Vec<u16> = chars.iter().filter_map(|&c| face.glyph_index(c)).map(|g| g.0).collect();
    while let Some(g) = todo.pop() {
        if usize::from(g) < n_glyphs && keep.insert(g) {
            todo.extend(components(glyph(usize::from(g))?));
        }
    }

    let mut new_glyf = Vec::new();
    let mut new_loca = Vec::with_capacity(4 * (n_glyphs + 1));
    for i in 0..n_glyphs {
        new_loca.extend_from_slice(&(new_glyf.len() as u32).to_be_bytes());
        if keep.contains(&(i as u16)) {
            new_glyf.extend_from_slice(glyph(i)?);
            while new_glyf.len() % 4 != 0 {
                new_glyf.push(0);
            }
        }
    }
    new_loca.extend_from_slice(&(new_glyf.len() as u32).to_be_bytes());

    let mut tables: Vec<([u8; 4], Vec<u8>)> = Vec::new();
    for rec in raw.table_records {
        let tag = rec.tag.to_bytes();
        let data = raw.table(rec.tag)?;
        let new = match &tag {
            b"glyf" => new_glyf.clone(),
            b"loca" => new_loca.clone(),
            b"head" => {
                let mut h = data.to_vec();
                h.get_mut(8..12)?.copy_from_slice(&[0; 4]); // checkSumAdjustment, set below
                h.get_mut(50..52)?.copy_from_slice(&1u16.to_be_bytes()); // long loca
                h
            }
            b"post" => {
                let mut p = data.get(..32)?.to_vec();
                p[..4].copy_from_slice(&0x0003_0000u32.to_be_bytes());
                p
            }
            _ => data.to_vec(),
        };
        tables.push((tag, new));
    }
    tables.sort_by_key(|a| a.0);

    // The sfnt: offset table, table records, 4-byte aligned table data.
    let n = tables.len() as u16;
    let entry_selector = 15 - n.leading_zeros() as u16;
    let search_range = 16u16 << entry_selector;
    let mut out = Vec::new();
    out.extend_from_slice(&0x0001_0000u32.to_be_bytes());
    out.extend_from_slice(&n.to_be_bytes());
    out.extend_from_slice(&search_range.to_be_bytes());
    out.extend_from_slice(&entry_selector.to_be_bytes());
    out.extend_from_slice(&(n * 16 - search_range).to_be_bytes());
    let mut at = 12 + 16 * tables.len();
    let mut head_at = None;
    for (tag, data) in &tables {
        out.extend_from_slice(tag);
        out.extend_from_slice(&checksum(data).to_be_bytes());
        out.extend_from_slice(&(at as u32).to_be_bytes());
        out.extend_from_slice(&(data.len() as u32).to_be_bytes());
        if tag == b"head" {
            head_at = Some(at);
        }
        at += data.len().div_ceil(4) * 4;
    }
    for (_, data) in &tables {
        out.extend_from_slice(data);
        out.resize(out.len().div_ceil(4) * 4, 0);
    }
    let adjust = 0xB1B0_AFBAu32.wrapping_sub(checksum(&out));
    out.get_mut(head_at? + 8..head_at? + 12)?
        .copy_from_slice(&adjust.to_be_bytes());
    Some(out)
}

/// A WOFF table's stored form: zlib-compressed (best level) when that makes it smaller, else
/// the table itself.
fn compress(data: &[u8]) -> Option<Vec<u8>> {
    let mut z = ZlibEncoder::new(Vec::new(), Compression::best());
    z.write_all(data).ok()?;
    let packed = z.finish().ok()?;
    Some(if packed.len() < data.len() {
        packed
    } else {
        data.to_vec()
    })
}

/// The stored form of one table content, computed once ([`pack`]).
type PackedTable = Arc<OnceLock<Option<Arc<Vec<u8>>>>>;

/// At most this many tables are remembered (a report of the crate's font needs about 30:
/// the ≈ 17 tables that every subset copies unchanged, and its subsets' `glyf`, `loca` and
/// `head`).
const PACKED_LIMIT: usize = 256;

/// [`compress`], remembered by content: the tables a subset copies unchanged (`GPOS`, `hmtx`,
/// `kern`, `name`, `cmap`, …, ≈ 125 KB of DejaVu Sans) are the same in every SVG of a report,
/// and compressing them at the best level was most of the cost of a subset. Each content is
/// compressed once, also when several threads ask for it at the same time (the others wait
/// for it). The bytes are exactly those of [`compress`]; the memory is bounded by
/// [`PACKED_LIMIT`] (the memo is emptied when full).
fn pack(data: &[u8]) -> Option<Arc<Vec<u8>>> {
    static PACKED: OnceLock<Mutex<HashMap<Vec<u8>, PackedTable>>> = OnceLock::new();
    let cell = {
        let mut memo = PACKED.get_or_init(Default::default).lock().ok()?;
        match memo.get(data) {
            Some(cell) => Arc::clone(cell),
            None => {
                if memo.len() >= PACKED_LIMIT {
                    memo.clear();
                }
                Arc::clone(memo.entry(data.to_vec()).or_default())
            }
        }
    };
    cell.get_or_init(|| compress(data).map(Arc::new)).clone()
}

/// Pack a TrueType (sfnt) file as WOFF 1.0: the same tables, each zlib-compressed when that
/// makes it smaller.
pub fn woff(sfnt: &[u8]) -> Option<Vec<u8>> {
    let n = usize::from(u16_at(sfnt, 4)?);
    let mut entries = Vec::with_capacity(n);
    for k in 0..n {
        let r = 12 + 16 * k;
        let tag = sfnt.get(r..r + 4)?;
        let sum = u32_at(sfnt, r + 4)?;
        let (off, len) = (u32_at(sfnt, r + 8)? as usize, u32_at(sfnt, r + 12)? as usize);
        let data = sfnt.get(off..off + len)?;
        entries.push((tag, sum, len, pack(data)?));
    }
    let mut body = Vec::new();
    let mut dir = Vec::new();
    let data_start = 44 + 20 * n;
    for (tag, sum, len, stored) in &entries {
        dir.extend_from_slice(tag);
        dir.extend_from_slice(&((data_start + body.len()) as u32).to_be_bytes());
        dir.extend_from_slice(&(stored.len() as u32).to_be_bytes());
        dir.extend_from_slice(&(*len as u32).to_be_bytes());
        dir.extend_from_slice(&sum.to_be_bytes());
        body.extend_from_slice(stored);
        body.resize(body.len().div_ceil(4) * 4, 0);
    }
    let total = data_start + body.len();
    let sfnt_size = 12 + 16 * n + entries.iter().map(|e| e.2.div_ceil(4) * 4).sum::<usize>();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"wOFF");
    out.extend_from_slice(sfnt.get(0..4)?);
    out.extend_from_slice(&(total as u32).to_be_bytes());
    out.extend_from_slice(&(n as u16).to_be_bytes());
    out.extend_from_slice(&0u16.to_be_bytes());
    out.extend_from_slice(&(sfnt_size as u32).to_be_bytes());
    out.extend_from_slice(&1u16.to_be_bytes()); // font version 1.0
    out.extend_from_slice(&0u16.to_be_bytes());
    out.extend_from_slice(&[0; 20]); // no metadata, no private data
    out.extend_from_slice(&dir);
    out.extend_from_slice(&body);
    Some(out)
}

/// [`subset_sfnt`] packed as WOFF ([`woff`]).
pub fn subset_woff(font: &[u8], text: &str) -> Option<Vec<u8>> {
    woff(&subset_sfnt(font, text)?)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::FONT_BYTES;

    fn has_outline(font: &[u8], c: char) -> bool {
        let face = ttf_parser::Face::parse(font, 0).unwrap();
        let g = face.glyph_index(c).unwrap();
        face.glyph_bounding_box(g).is_some()
    }

    #[test]
    fn subset_keeps_the_text_glyphs_and_ids_and_empties_the_others() {
        let sub = subset_sfnt(FONT_BYTES, "Ω = 2.0 ffi").unwrap();
        let (full, small) = (
            ttf_parser::Face::parse(FONT_BYTES, 0).unwrap(),
            ttf_parser::Face::parse(&sub, 0).unwrap(),
        );
        assert_eq!(full.number_of_glyphs(), small.number_of_glyphs());
        for c in ['Ω', '2', '.', '0', 'f', 'i', '\u{FB03}', 'A', 'z', 'α'] {
            assert_eq!(full.glyph_index(c), small.glyph_index(c), "{c}");
            assert!(has_outline(&sub, c), "{c} kept");
        }
        for c in ['é', 'ж', 'ф', '€'] {
            assert!(has_outline(FONT_BYTES, c) && !has_outline(&sub, c), "{c} emptied");
        }
        // Kerning and substitution tables are kept as they were.
        for t in [b"kern", b"GPOS", b"GSUB", b"hmtx", b"cmap"] {
            let tag = ttf_parser::Tag::from_bytes(t);
            assert_eq!(full.raw_face().table(tag), small.raw_face().table(tag));
        }
        // Whole-file checksum: every table's, and the head adjustment, are consistent.
        assert_eq!(checksum(&sub), 0xB1B0_AFBA);
        assert!(sub.len() < FONT_BYTES.len() / 3, "{} bytes", sub.len());
    }

    #[test]
    fn composite_glyphs_keep_their_components() {
        // 'é' is a composite of 'e' and the acute accent in DejaVu Sans.
        let sub = subset_sfnt(FONT_BYTES, "é").unwrap();
        assert!(has_outline(&sub, 'é'));
        let face = ttf_parser::Face::parse(&sub, 0).unwrap();
        let mut b = ttf_parser::Rect {
            x_min: 0,
            y_min: 0,
            x_max: 0,
            y_max: 0,
        };
        struct Count(usize);
        impl ttf_parser::OutlineBuilder for Count {
            fn move_to(&mut self, _: f32, _: f32) {
                self.0 += 1;
            }
            fn line_to(&mut self, _: f32, _: f32) {}
            fn quad_to(&mut self, _: f32, _: f32, _: f32, _: f32) {}
            fn curve_to(&mut self, _: f32, _: f32, _: f32, _: f32, _: f32, _: f32) {}
            fn close(&mut self) {}
        }
        let mut count = Count(0);
        if let Some(r) = face.outline_glyph(face.glyph_index('é').unwrap(), &mut count) {
            b = r;
        }
        assert!(count.0 >= 3, "e (2 contours) + accent: {} contours", count.0);
        assert!(b.y_max > 1500, "accent above the x-height: {b:?}");
    }

    #[test]
    fn packed_tables_are_the_compressed_tables_whatever_was_packed_before() {
        let tables: [&[u8]; 3] = [
            &[7; 4000],
            b"abc",
            &[1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 7, 7, 7, 7, 7, 7, 7, 7],
        ];
        for _ in 0..2 {
            for t in tables {
                assert_eq!(*pack(t).unwrap(), compress(t).unwrap());
            }
        }
        // Compressed when smaller, stored as it is when not.
        assert!(pack(tables[0]).unwrap().len() < 100);
        assert_eq!(*pack(b"abc").unwrap(), b"abc".to_vec());
    }

    #[test]
    fn woff_header_and_tables_are_consistent() {
        let sfnt = subset_sfnt(FONT_BYTES, "abc").unwrap();
        let w = woff(&sfnt).unwrap();
        assert_eq!(&w[..4], b"wOFF");
        assert_eq!(u32_at(&w, 8).unwrap() as usize, w.len());
        let n = usize::from(u16_at(&w, 12).unwrap());
        assert_eq!(n, usize::from(u16_at(&sfnt, 4).unwrap()));
        assert_eq!(u32_at(&w, 16).unwrap() as usize, sfnt.len());
        for k in 0..n {
            let e = 44 + 20 * k;
            let (off, comp, orig) = (
                u32_at(&w, e + 4).unwrap() as usize,
                u32_at(&w, e + 8).unwrap() as usize,
                u32_at(&w, e + 12).unwrap() as usize,
            );
            let data = if comp < orig {
                let mut d = Vec::new();
                std::io::Read::read_to_end(&mut flate2::read::ZlibDecoder::new(&w[off..off + comp]), &mut d).unwrap();
                d
            } else {
                w[off..off + comp].to_vec()
            };
            assert_eq!(data.len(), orig);
            // The head table's checksum is taken with its checkSumAdjustment zeroed.
            let mut data = data;
            if &w[e..e + 4] == b"head" {
                data[8..12].copy_from_slice(&[0; 4]);
            }
            assert_eq!(checksum(&data), u32_at(&w, e + 16).unwrap());
        }
        assert!(w.len() < 60_000, "{} bytes", w.len());
    }
}
