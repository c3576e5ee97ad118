//! A clip's frames as an animated GIF, encoded as they come: one palette for the whole clip
//! (255 colours NeuQuant learns on the first frame, so the colours do not flicker from frame
//! to frame, and a transparent entry for unchanged pixels), each pixel mapped to its nearest
//! entry, and the frames looping.

use crate::app::error::VideoError;
use color_quant::NeuQuant;
use eframe::egui;
use std::collections::HashMap;

/// NeuQuant's sampling factor: it learns on every 10th pixel (1 is every pixel, 30 its
/// coarsest); a screen's flat colours and anti-aliased edges need no more.
const SAMPLING: i32 = 10;

/// The palette's colours; the index after them is transparent: a pixel that did not change since
/// the last frame shows it through (long runs of one index, which LZW packs to little).
const COLOURS: usize = 255;
const UNCHANGED: u8 = COLOURS as u8;

/// The palette and the colours already mapped to it (a screen has a few thousand colours).
struct Palette {
    quantiser: NeuQuant,
    /// The entries, RGB.
    entries: Vec<[u8; 3]>,
    mapped: HashMap<[u8; 3], u8>,
}

impl Palette {
    fn learn(image: &egui::ColorImage) -> Self {
        let rgba: Vec<u8> = image
            .pixels
            .iter()
            .flat_map(|c| [c.r(), c.g(), c.b(), 255])
            .collect();
        let quantiser = NeuQuant::new(SAMPLING, COLOURS, &rgba);
        let entries = quantiser
            .color_map_rgb()
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        Self {
            quantiser,
            entries,
            mapped: HashMap::new(),
        }
    }

    /// The entry nearest `colour` (squared RGB distance, the first of equals): NeuQuant's own
    /// search stops early and may miss it by a few levels.
    fn index(&mut self, colour: egui::Color32) -> u8 {
        let rgb = [colour.r(), colour.g(), colour.b()];
        let entries = &self.entries;
        *self
            .mapped
            .entry(rgb)
            .or_insert_with(|| nearest(entries, rgb))
    }
}

/// The index of the entry nearest `rgb`; 255 entries at most, so it fits a byte.
pub fn nearest(entries: &[[u8; 3]], rgb: [u8; 3]) -> u8 {
    let distance = |e: &[u8; 3]| -> u32 {
        (0..3)
            .map(|c| u32::from(e[c].abs_diff(rgb[c])).pow(2))
            .sum()
    };
    let mut best = (u32::MAX, 0);
    for (index, entry) in entries.iter().enumerate() {
        let d = distance(entry);
        if d < best.0 {
            best = (d, index);
        }
    }
    best.1 as u8
}

pub struct ClipGif {
    encoder: Option<gif::Encoder<Vec<u8>>>,
    palette: Option<Palette>,
    /// The last frame's indices.
    previous: Vec<u8>,
    /// The first frame's size, pixels: every frame is drawn at it.
    size: [usize; 2],
    /// Each frame's time on screen, hundredths of a second (GIF's unit).
    delay: u16,
    pub frames: usize,
}

impl ClipGif {
    pub fn new(delay: u16) -> Self {
        Self {
            encoder: None,
            palette: None,
            previous: Vec::new(),
            size: [0, 0],
            delay,
            frames: 0,
        }
    }

    pub fn size(&self) -> [usize; 2] {
        self.size
    }

    /// Adds a frame. The first sets the clip's size and palette; a later frame of another size
    /// (a message in the bar moved the views) is cut or padded to it from its top left.
    pub fn add(&mut self, image: &egui::ColorImage) -> Result<(), VideoError> {
        let fail = |e: gif::EncodingError| VideoError::Encode(e.to_string());
        if self.encoder.is_none() {
            let [width, height] = image.size;
            let (Ok(w), Ok(h)) = (u16::try_from(width), u16::try_from(height)) else {
                return Err(VideoError::TooLarge { width, height });
            };
            let palette = Palette::learn(image);
            let mut table = palette.quantiser.color_map_rgb();
            // The transparent entry's colour is never shown.
            table.extend_from_slice(&[0, 0, 0]);
            let mut encoder = gif::Encoder::new(Vec::new(), w, h, &table).map_err(fail)?;
            encoder.set_repeat(gif::Repeat::Infinite).map_err(fail)?;
            self.size = image.size;
            self.palette = Some(palette);
            self.encoder = Some(encoder);
        }
        let (Some(encoder), Some(palette)) = (&mut self.encoder, &mut self.palette) else {
            return Err(VideoError::Encode("no encoder".into()));
        };
        let [width, height] = self.size;
        let background = image.pixels.first().copied().unwrap_or_default();
        let mut indices = Vec::with_capacity(width * height);
        for y in 0..height {
            for x in 0..width {
                let colour = if x < image.size[0] && y < image.size[1] {
                    image.pixels[y * image.size[0] + x]
                } else {
                    background
                };
                indices.push(palette.index(colour));
            }
        }
        let mut shown = indices.clone();
        if self.previous.len() == indices.len() {
            for (index, before) in shown.iter_mut().zip(&self.previous) {
                if index == before {
                    *index = UNCHANGED;
                }
            }
        }
        self.previous = indices;
        // The size was checked against u16 on the first frame.
        let mut frame =
            gif::Frame::from_indexed_pixels(width as u16, height as u16, shown, Some(UNCHANGED));
        frame.delay = self.delay;
        // Each frame is drawn over the last.
        frame.dispose = gif::DisposalMethod::Keep;
        encoder.write_frame(&frame).map_err(fail)?;
        self.frames += 1;
        Ok(())
    }

    /// The GIF's bytes (None: no frame was added).
    pub fn finish(self) -> Result<Option<Vec<u8>>, VideoError> {
        match self.encoder {
            Some(encoder) => encoder
                .into_inner()
                .map(Some)
                .map_err(|e| VideoError::Encode(e.to_string())),
            None => Ok(None),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use image::AnimationDecoder;

    fn image(size: [usize; 2], colour: impl Fn(usize, usize) -> egui::Color32) -> egui::ColorImage {
        let pixels = (0..size[1])
            .flat_map(|y| (0..size[0]).map(move |x| (x, y)))
            .map(|(x, y)| colour(x, y))
            .collect();
        egui::ColorImage::new(size, pixels)
    }

    fn decoded(gif: &[u8]) -> Vec<image::RgbaImage> {
        image::codecs::gif::GifDecoder::new(std::io::Cursor::new(gif))
            .unwrap()
            .into_frames()
            .collect_frames()
            .unwrap()
            .into_iter()
            .map(|frame| frame.into_buffer())
            .collect()
    }

    #[test]
    fn frames_come_back_as_drawn_unchanged_pixels_shown_through_and_other_sizes_fitted() {
        let (dark, red, blue) = (
            egui::Color32::from_rgb(20, 20, 30),
            egui::Color32::from_rgb(220, 40, 40),
            egui::Color32::from_rgb(40, 60, 220),
        );
        let first = image([8, 4], |x, _| if x < 4 { dark } else { red });
        // One pixel changes: the rest is transparent over the first frame.
        let second = image([8, 4], |x, y| match (x, y) {
            (0, 0) => blue,
            (x, _) if x < 4 => dark,
            _ => red,
        });
        // Larger: cut to 8 x 4; smaller: padded with its first pixel.
        let larger = image([10, 6], |_, _| blue);
        let smaller = image([2, 2], |_, _| red);
        let mut clip = ClipGif::new(4);
        for frame in [&first, &second, &larger, &smaller] {
            clip.add(frame).unwrap();
        }
        assert_eq!((clip.frames, clip.size()), (4, [8, 4]));
        let gif = clip.finish().unwrap().unwrap();
        let frames = decoded(&gif);
        assert_eq!(frames.len(), 4);
        let table = gif::DecodeOptions::new()
            .read_info(std::io::Cursor::new(&gif))
            .unwrap()
            .global_palette()
            .unwrap()
            .to_vec();
        let entries: Vec<[u8; 3]> = table[..3 * COLOURS]
            .chunks_exact(3)
            .map(|c| [c[0], c[1], c[2]])
            .collect();
        let through_palette = |c: egui::Color32| {
            let [r, g, b] = entries[usize::from(nearest(&entries, [c.r(), c.g(), c.b()]))];
            egui::Color32::from_rgb(r, g, b)
        };
        let rgb = |frame: &image::RgbaImage, x, y| {
            let p = frame.get_pixel(x, y);
            egui::Color32::from_rgb(p[0], p[1], p[2])
        };
        // The second frame as stored: only its changed pixel is drawn, the rest transparent.
        let mut options = gif::DecodeOptions::new();
        options.set_color_output(gif::ColorOutput::Indexed);
        let mut reader = options.read_info(std::io::Cursor::new(&gif)).unwrap();
        reader.read_next_frame().unwrap();
        let second_stored = reader.read_next_frame().unwrap().unwrap();
        assert_eq!(second_stored.transparent, Some(UNCHANGED));
        assert_eq!(second_stored.dispose, gif::DisposalMethod::Keep);
        let drawn: Vec<usize> = (0..second_stored.buffer.len())
            .filter(|&i| second_stored.buffer[i] != UNCHANGED)
            .collect();
        assert_eq!(drawn, [0]);
        let shown = [dark, red, blue].map(through_palette);
        assert!(shown[0] != shown[1] && shown[1] != shown[2] && shown[0] != shown[2]);
        // Each pixel is its colour's nearest entry (the shown one, or the one below).
        for (frame, expected) in frames.iter().zip([&first, &second, &larger, &smaller]) {
            assert_eq!(frame.dimensions(), (8, 4));
            for y in 0..4 {
                for x in 0..8 {
                    let want = if x < expected.size[0] as u32 && y < expected.size[1] as u32 {
                        expected.pixels[y as usize * expected.size[0] + x as usize]
                    } else {
                        expected.pixels[0]
                    };
                    assert_eq!(rgb(frame, x, y), through_palette(want), "({x}, {y})");
                }
            }
        }
    }

    #[test]
    fn a_frame_wider_than_a_gif_holds_is_refused_by_its_size() {
        let wide = image([70_000, 1], |_, _| egui::Color32::BLACK);
        assert_eq!(
            ClipGif::new(4).add(&wide),
            Err(VideoError::TooLarge {
                width: 70_000,
                height: 1
            })
        );
        assert_eq!(ClipGif::new(4).finish(), Ok(None));
    }
}
