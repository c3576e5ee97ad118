//! Pictures for a handout: the whole window, the arm view or one plot as a PNG, taken with
//! egui's screenshot command and cropped. The plots are drawn with axis labels, units and a
//! legend for the picture (only then), over the time window they show. Natively a save dialog
//! asks where; in the browser the picture is a download.

use super::files;
use crate::app::error::{AppError, ExportError};
use crate::app::lang::{names, tr};
use eframe::egui;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

/// What a picture shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Window,
    /// The arm view and the plots together, as Record records them.
    Views,
    Arm,
    /// A plot by its name (`torque`).
    Plot(&'static str),
}

impl Target {
    /// The menu's label, and what the picture's file is called after.
    pub fn label(self) -> &'static str {
        match self {
            Target::Window => "whole window",
            Target::Views => "arm and plots",
            Target::Arm => "arm view",
            Target::Plot(name) => crate::plots::plot(name).map_or(name, |plot| plot.label),
        }
    }

    /// The menu's label in the UI's language ([`Target::label`] stays English: it names the
    /// picture's file and the button's rect).
    pub fn menu_label(self) -> String {
        match self {
            Target::Window => tr!("lab-picture-target-window"),
            Target::Views => tr!("lab-picture-target-views"),
            Target::Arm => tr!("lab-picture-target-arm"),
            Target::Plot(name) => {
                crate::plots::plot(name).map_or(name.to_string(), names::plot_label)
            }
        }
    }

    /// What the picture is called in its file name: `window`, `arm`, a plot by its label.
    fn name(self) -> String {
        match self {
            Target::Window => "window".into(),
            Target::Views => "views".into(),
            Target::Arm => "arm".into(),
            Target::Plot(_) => self.label().replace('\'', "-dot"),
        }
    }
}

/// Where an export stands.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Stage {
    /// Asked for this frame; the next one draws the plots labelled.
    Asked(Target),
    /// Drawn labelled; the screenshot is taken at the end of the frame that counts this down to
    /// 0 (the plots settle their axes' widths and their lines' simplification over a frame or
    /// two after a change of size).
    Labelled(Target, u8),
    /// The screenshot is on its way; the region to keep, in points; the frames it has been
    /// waited for.
    Taken(Target, egui::Rect, u32),
}

/// Save PNG in the page status: under way, and the last picture.
#[derive(serde::Serialize)]
pub struct ExportStatus<'a> {
    pub busy: bool,
    pub last: Option<PictureStatus<'a>>,
}

#[derive(serde::Serialize)]
pub struct PictureStatus<'a> {
    pub file_name: &'a str,
    pub bytes: usize,
    pub size: [usize; 2],
}

/// An exported picture.
#[derive(Debug, Clone, PartialEq)]
pub struct Exported {
    pub file_name: String,
    pub png: Vec<u8>,
    /// Pixels.
    pub size: [usize; 2],
}

pub struct Export {
    stage: Option<Stage>,
    sender: Sender<Arc<egui::ColorImage>>,
    receiver: Receiver<Arc<egui::ColorImage>>,
    /// Whether a picture is saved (a dialog or a download); the tests keep it in `last`.
    pub save: bool,
    pub last: Option<Exported>,
}

impl Default for Export {
    fn default() -> Self {
        let (sender, receiver) = channel();
        Self {
            stage: None,
            sender,
            receiver,
            save: true,
            last: None,
        }
    }
}

impl Export {
    pub fn request(&mut self, target: Target) {
        self.stage = Some(Stage::Asked(target));
    }

    /// Whether the plots are to be drawn labelled this frame.
    pub fn labelling(&self) -> bool {
        matches!(self.stage, Some(Stage::Labelled(..) | Stage::Taken(..)))
    }

    pub fn busy(&self) -> bool {
        self.stage.is_some()
    }

    /// The plot drawn alone in the column while its picture is taken (the column's height
    /// makes a picture a handout can use; the screen layout is back the frame after).
    pub fn solo_plot(&self) -> Option<&'static str> {
        match self.stage {
            Some(Stage::Labelled(Target::Plot(name), _) | Stage::Taken(Target::Plot(name), ..)) => {
                Some(name)
            }
            _ => None,
        }
    }

    /// At the end of a frame: moves a picture on, and takes the screenshot of a labelled
    /// frame; `region` says where a target was drawn this frame, in points (None: not shown).
    pub fn end_of_frame(
        &mut self,
        ctx: &egui::Context,
        region: impl Fn(Target) -> Option<egui::Rect>,
    ) -> Result<(), ExportError> {
        match self.stage {
            Some(Stage::Asked(target)) => {
                self.stage = Some(Stage::Labelled(target, SETTLING_FRAMES));
                ctx.request_repaint();
            }
            Some(Stage::Labelled(target, frames)) if frames > 0 => {
                self.stage = Some(Stage::Labelled(target, frames - 1));
                ctx.request_repaint();
            }
            Some(Stage::Labelled(target, _)) => {
                let Some(region) = region(target) else {
                    self.stage = None;
                    return Err(ExportError::NotShown(target.name()));
                };
                let sender = self.sender.clone();
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
                    egui::ScreenshotCallback::new(move |image| {
                        // The app is gone only when closing.
                        let _ = sender.send(image);
                    }),
                ));
                self.stage = Some(Stage::Taken(target, region, 0));
                ctx.request_repaint();
            }
            Some(Stage::Taken(..)) | None => {}
        }
        Ok(())
    }

    /// At the start of a frame: a screenshot that arrived is cropped, encoded and saved as
    /// `STEM-TARGET.png`. Returns what the top bar says (None: nothing arrived).
    pub fn poll(&mut self, ctx: &egui::Context, stem: &str) -> Option<Result<String, AppError>> {
        let Some(Stage::Taken(target, region, waited)) = self.stage else {
            return None;
        };
        let Some(image) = self.receiver.try_iter().last() else {
            // It comes a frame or two after it is asked for; a lost one (a renderer that
            // dropped it) never comes, and Save PNG and Record are free again.
            if waited >= PICTURE_WAIT_FRAMES {
                self.stage = None;
                return Some(Err(ExportError::NoPicture(target.name()).into()));
            }
            self.stage = Some(Stage::Taken(target, region, waited + 1));
            ctx.request_repaint();
            return None;
        };
        self.stage = None;
        let Some(picture) = crop(&image, region, ctx.pixels_per_point()) else {
            return Some(Err(ExportError::NotShown(target.name()).into()));
        };
        let file_name = format!(
            "{}-{}.png",
            files::file_stem(stem),
            files::file_stem(&target.name())
        );
        // A download's own failure is reported as one, not as encoding.
        let png = match encode_png(&picture) {
            Ok(png) => png,
            Err(error) => return Some(Err(error.into())),
        };
        if self.save
            && let Err(error) = files::save_bytes(&file_name, "image/png", png.clone())
        {
            return Some(Err(error.into()));
        }
        let (f, [w, h]) = (file_name.as_str(), picture.size.map(|n| n.to_string()));
        let message = tr!("lab-picture-saved", file = f, width = w, height = h);
        self.last = Some(Exported {
            file_name,
            png,
            size: picture.size,
        });
        Some(Ok(message))
    }

    /// The picture's state for the page status.
    pub fn status(&self) -> ExportStatus<'_> {
        ExportStatus {
            busy: self.busy(),
            last: self.last.as_ref().map(|e| PictureStatus {
                file_name: &e.file_name,
                bytes: e.png.len(),
                size: e.size,
            }),
        }
    }
}

/// The part of a screenshot inside `region` (points); None when nothing of it is inside.
pub fn crop(
    image: &egui::ColorImage,
    region: egui::Rect,
    pixels_per_point: f32,
) -> Option<egui::ColorImage> {
    // Within the image: region() indexes its pixels.
    let whole = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(image.size[0] as f32, image.size[1] as f32) / pixels_per_point,
    );
    let region = region.intersect(whole);
    (region.width() >= 1.0 && region.height() >= 1.0)
        .then(|| image.region(&region, Some(pixels_per_point)))
}

/// `image` as PNG bytes.
pub fn encode_png(image: &egui::ColorImage) -> Result<Vec<u8>, ExportError> {
    let [width, height] = image.size;
    let mut bytes = Vec::new();
    let fail = |e: png::EncodingError| ExportError::Encode(e.to_string());
    let mut encoder = png::Encoder::new(&mut bytes, width as u32, height as u32);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder.write_header().map_err(fail)?;
    writer.write_image_data(image.as_raw()).map_err(fail)?;
    writer.finish().map_err(fail)?;
    Ok(bytes)
}

/// Frames to wait for a screenshot, for a picture or a clip's frame: it comes a frame or two
/// after it is asked for (frames, not seconds: a hidden page draws none).
pub const PICTURE_WAIT_FRAMES: u32 = 60;

/// Frames drawn labelled before the picture is taken.
const SETTLING_FRAMES: u8 = 2;

/// Points kept around a plot: its title above, its axis labels beside and below.
pub const PLOT_MARGIN: f32 = 4.0;
