//! Text of the PNG figures, laid out properly.
//!
//! plotters' bitmap text (its `ab_glyph` font, `FontDataInternal::draw` in plotters 0.3.7)
//! draws every glyph's pixels from the glyph's integer pen position, truncated, and ignores
//! the glyph's pixel bounds: the left side bearing of each glyph (`px_bounds().min.x`) is
//! dropped and the fractional pen position is lost. Glyphs with a large left bearing ("n",
//! "m", "u", "r") then sit too far left and those after narrow glyphs too far right, so the
//! words fall apart ("circum ferential", "frequ ency"); the vertical axis labels show it most
//! because they are the longest words. [`GoodText`] wraps a backend and replaces its
//! `draw_text`: the text is laid out horizontally with fractional pen positions and kerning
//! (ab_glyph, the same font), rasterised into one coverage buffer (overlapping glyph edges
//! are added, not blended twice), and the buffer's pixels are then placed through the
//! style's rotation — a rotation by a multiple of 90° maps pixels to pixels exactly, so a
//! rotated label is the horizontal one turned. Everything else is passed to the wrapped
//! backend unchanged.

use ab_glyph::{point, Font, FontRef, PxScale, ScaleFont};
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind};

/// A horizontal line of text rasterised: coverage in [0, 1], row-major, `w × h` pixels; the
/// layout box is `box_w × box_h` (advance width × ascent − descent) with its top left at
/// pixel `(-left, -top)` of the buffer (the ink may stick out of the box).
#[derive(Debug, Clone, PartialEq)]
pub struct TextRaster {
    /// Width of the buffer \[px\].
    pub w: usize,
    /// Height of the buffer \[px\].
    pub h: usize,
    /// Coverage, `h` rows of `w`.
    pub coverage: Vec<f32>,
    /// Column of the buffer where the layout box starts.
    pub left: i32,
    /// Row of the buffer where the layout box starts.
    pub top: i32,
    /// Width of the layout box (sum of advances and kerning) \[px\].
    pub box_w: f32,
    /// Height of the layout box (ascent − descent) \[px\].
    pub box_h: f32,
}

/// The layout box of `text` at `size` px (ab_glyph's scale: ascent − descent = size):
/// (advance width with kerning, ascent − descent).
pub fn text_box(font: &FontRef<'_>, size: f32, text: &str) -> (f32, f32) {
    let f = font.as_scaled(PxScale::from(size));
    let mut x = 0.0f32;
    let mut prev = None;
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(p) = prev {
            x += f.kern(p, id);
        }
        x += f.h_advance(id);
        prev = Some(id);
    }
    (x, f.ascent() - f.descent())
}

/// Rasterise `text` horizontally at `size` px: pen positions are fractional (advance plus
/// kerning), each glyph is outlined at its own position and drawn at its pixel bounds.
pub fn rasterise(font: &FontRef<'_>, size: f32, text: &str) -> TextRaster {
    let f = font.as_scaled(PxScale::from(size));
    let (box_w, box_h) = text_box(font, size, text);
    let ascent = f.ascent();
    let mut outlines = Vec::new();
    let mut x = 0.0f32;
    let mut prev = None;
    for c in text.chars() {
        let id = f.glyph_id(c);
        if let Some(p) = prev {
            x += f.kern(p, id);
        }
        if let Some(o) = f.outline_glyph(id.with_scale_and_position(f.scale(), point(x, ascent))) {
            outlines.push(o);
        }
        x += f.h_advance(id);
        prev = Some(id);
    }
    let (mut x0, mut y0, mut x1, mut y1) = (0i32, 0i32, box_w.ceil() as i32, box_h.ceil() as i32);
    for o in &outlines {
        let b = o.px_bounds();
        x0 = x0.min(b.min.x as i32);
        y0 = y0.min(b.min.y as i32);
        x1 = x1.max(b.max.x as i32);
        y1 = y1.max(b.max.y as i32);
    }
    let (w, h) = ((x1 - x0) as usize, (y1 - y0) as usize);
    let mut coverage = vec![0.0f32; w * h];
    for o in &outlines {
        let b = o.px_bounds();
        let (ox, oy) = (b.min.x as i32 - x0, b.min.y as i32 - y0);
        o.draw(|gx, gy, c| {
            let (px, py) = (ox + gx as i32, oy + gy as i32);
            if px >= 0 && py >= 0 && (px as usize) < w && (py as usize) < h {
                let v = &mut coverage[py as usize * w + px as usize];
                *v = (*v + c).min(1.0);
            }
        });
    }
    TextRaster {
        w,
        h,
        coverage,
        left: -x0,
        top: -y0,
        box_w,
        box_h,
    }
}

/// The font of the figures, for [`rasterise`].
pub fn figure_font() -> FontRef<'static> {
    FontRef::try_from_slice(crate::plot::FONT_BYTES).expect("the embedded DejaVu Sans parses")
}

/// A drawing backend whose text is drawn by [`rasterise`] (see the module documentation);
/// every other call goes to the wrapped backend.
pub struct GoodText<B> {
    inner: B,
    font: FontRef<'static>,
}

impl<B: DrawingBackend> GoodText<B> {
    /// Wrap `inner`; its text is drawn with the figures' font.
    pub fn new(inner: B) -> Self {
        Self {
            inner,
            font: figure_font(),
        }
    }
}

impl<B: DrawingBackend> DrawingBackend for GoodText<B> {
    type ErrorType = B::ErrorType;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.ensure_prepared()
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.present()
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_pixel(point, color)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_line(from, to, style)
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_rect(upper_left, bottom_right, style, fill)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_path(path, style)
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.draw_circle(center, radius, style, fill)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.fill_polygon(vert, style)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        size: (u32, u32),
        src: &[u8],
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        self.inner.blit_bitmap(pos, size, src)
    }

    fn estimate_text_size<TStyle: BackendTextStyle>(
        &self,
        text: &str,
        style: &TStyle,
    ) -> Result<(u32, u32), DrawingErrorKind<Self::ErrorType>> {
        let (w, h) = text_box(&self.font, style.size() as f32, text);
        Ok((w.ceil() as u32, h.ceil() as u32))
    }

    /// The text laid out by [`rasterise`], anchored as plotters anchors its layout box, then
    /// turned by the style's transform about the anchor.
    fn draw_text<TStyle: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &TStyle,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<Self::ErrorType>> {
        let color = style.color();
        if color.alpha == 0.0 || text.is_empty() {
            return Ok(());
        }
        let r = rasterise(&self.font, style.size() as f32, text);
        let (bw, bh) = (r.box_w.round() as i32, r.box_h.round() as i32);
        let dx = match style.anchor().h_pos {
            HPos::Left => 0,
            HPos::Right => -bw,
            HPos::Center => -bw / 2,
        };
        let dy = match style.anchor().v_pos {
            VPos::Top => 0,
            VPos::Center => -bh / 2,
            VPos::Bottom => -bh,
        };
        let trans = style.transform();
        let (w, h) = self.get_size();
        for row in 0..r.h {
            for col in 0..r.w {
                let c = r.coverage[row * r.w + col];
                if c <= 0.0 {
                    continue;
                }
                let (x, y) = trans.transform(col as i32 - r.left + dx, row as i32 - r.top + dy);
                let (x, y) = (pos.0 + x, pos.1 + y);
                if x >= 0 && y >= 0 && x < w as i32 && y < h as i32 {
                    self.inner.draw_pixel(
                        (x, y),
                        BackendColor {
                            alpha: color.alpha * f64::from(c),
                            rgb: color.rgb,
                        },
                    )?;
                }
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plot::register_font;
    use plotters::prelude::*;
    use plotters::style::text_anchor::Pos;
    use plotters::style::FontTransform;

    const LABEL: &str = "circumferential order n";
    const SIZE: f64 = 14.0;

    /// `LABEL` in black on white through [`GoodText`], centred, horizontal or rotated like a
    /// vertical axis label (reading upwards).
    fn render(rotated: bool) -> (Vec<u8>, u32, u32) {
        register_font();
        let (w, h) = if rotated { (40, 260) } else { (260, 40) };
        let mut buf = vec![255u8; (w * h * 3) as usize];
        {
            let style = TextStyle::from(("sans-serif", SIZE).into_font())
                .color(&BLACK)
                .pos(Pos::new(HPos::Center, VPos::Center));
            let style = if rotated {
                style.transform(FontTransform::Rotate270)
            } else {
                style
            };
            let root = GoodText::new(BitMapBackend::with_buffer(&mut buf, (w, h))).into_drawing_area();
            root.draw_text(LABEL, &style, (w as i32 / 2, h as i32 / 2)).unwrap();
            root.present().unwrap();
        }
        (buf, w, h)
    }

    /// Per position along the reading direction: whether any pixel across it has ink.
    fn ink_along(buf: &[u8], w: u32, h: u32, rotated: bool) -> Vec<bool> {
        let ink = |x: u32, y: u32| buf[((y * w + x) * 3) as usize] < 255;
        if rotated {
            (0..h).rev().map(|y| (0..w).any(|x| ink(x, y))).collect()
        } else {
            (0..w).map(|x| (0..h).any(|y| ink(x, y))).collect()
        }
    }

    /// The widths of the blank runs between the first and the last ink.
    fn gaps(ink: &[bool]) -> Vec<i32> {
        let (Some(a), Some(b)) = (ink.iter().position(|&i| i), ink.iter().rposition(|&i| i)) else {
            return vec![];
        };
        let mut out = vec![];
        let mut run = 0;
        for &i in &ink[a..=b] {
            if i {
                if run > 0 {
                    out.push(run);
                }
                run = 0;
            } else {
                run += 1;
            }
        }
        out
    }

    /// The blank runs the font's metrics give: each glyph's ink spans pen + its outline's
    /// x bounds (pen = the sum of the advances and kerning before it, unrounded); pixels a
    /// glyph touches have ink.
    fn metric_gaps() -> Vec<i32> {
        let font = figure_font();
        let f = font.as_scaled(PxScale::from(SIZE as f32));
        let s = f.h_scale_factor();
        let mut spans: Vec<(i32, i32)> = vec![];
        let (mut pen, mut prev) = (0.0f32, None);
        for c in LABEL.chars() {
            let id = f.glyph_id(c);
            if let Some(p) = prev {
                pen += f.kern(p, id);
            }
            if let Some(o) = font.outline(id) {
                spans.push((
                    (pen + o.bounds.min.x * s).floor() as i32,
                    (pen + o.bounds.max.x * s).ceil() as i32,
                ));
            }
            pen += f.h_advance(id);
            prev = Some(id);
        }
        let mut ink = vec![false; spans.iter().map(|s| s.1).max().unwrap() as usize + 1];
        for (a, b) in spans {
            ink[a.max(0) as usize..b as usize].iter_mut().for_each(|i| *i = true);
        }
        gaps(&ink)
    }

    /// The defect of plotters' bitmap text (glyphs at the truncated pen position without
    /// their left bearing) splits "circumferential" into "circum ferential" and changes the
    /// word space: its blank runs are [1, 1, 1, 1, 2, 1, 1, 1, 1, 1, 5, 1, 1, 5] against the
    /// metrics' [1, 2, 1, 1, 1, 1, 1, 1, 1, 5, 1, 4]. Here the horizontal and the rotated
    /// label both have exactly the metrics' gaps.
    #[test]
    fn letters_are_spaced_as_the_font_says_horizontal_and_rotated() {
        let want = metric_gaps();
        assert!(want.len() > 8, "{want:?}");
        for rotated in [false, true] {
            let (b, w, h) = render(rotated);
            assert_eq!(gaps(&ink_along(&b, w, h, rotated)), want, "rotated = {rotated}");
        }
    }

    /// A label rotated like a vertical axis label is the horizontal one turned by 90°, pixel
    /// for pixel (both centred on their anchor).
    #[test]
    fn rotated_label_is_the_horizontal_one_turned() {
        let (hb, hw, hh) = render(false);
        let (rb, rw, rh) = render(true);
        assert_eq!((hw, hh), (rh, rw));
        let px = |b: &[u8], w: u32, x: u32, y: u32| b[((y * w + x) * 3) as usize];
        let mut ink = 0;
        for y in 0..hh {
            for x in 1..hw {
                assert_eq!(px(&hb, hw, x, y), px(&rb, rw, y, hw - x), "at ({x}, {y})");
                ink += usize::from(px(&hb, hw, x, y) < 255);
            }
        }
        assert!(ink > 200, "{ink} ink pixels");
    }

    /// The layout box is what `estimate_text_size` reports and what anchoring uses: the
    /// advance width and ascent − descent, and the ink lies in it but for the overhangs.
    #[test]
    fn layout_box_and_raster_agree() {
        let font = figure_font();
        let r = rasterise(&font, SIZE as f32, LABEL);
        let (bw, bh) = text_box(&font, SIZE as f32, LABEL);
        assert_eq!((r.box_w, r.box_h), (bw, bh));
        assert!((bh - SIZE as f32).abs() < 1e-3, "{bh}");
        // DejaVu Sans: between 0.4 and 0.8 of the size per character of this label.
        let chars = LABEL.chars().count() as f32;
        assert!(bw > 0.4 * SIZE as f32 * chars && bw < 0.8 * SIZE as f32 * chars, "{bw}");
        let cols_with_ink: Vec<usize> = (0..r.w)
            .filter(|&c| (0..r.h).any(|y| r.coverage[y * r.w + c] > 0.0))
            .collect();
        let (first, last) = (
            cols_with_ink[0] as i32 - r.left,
            *cols_with_ink.last().unwrap() as i32 - r.left,
        );
        assert!((0..=2).contains(&first), "{first}");
        assert!(last <= bw.ceil() as i32 && last >= bw as i32 - 3, "{last} vs {bw}");
        assert!(rasterise(&font, SIZE as f32, "").coverage.iter().all(|&c| c == 0.0));
    }
}
