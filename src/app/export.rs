//! Pictures for a handout: the whole window, the arm view or one plot as a PNG, taken with
//! egui's screenshot command and cropped. The plots are drawn with axis labels, units and a
//! legend for the picture (only then), over the time window they show. Natively a save dialog
//! asks where; in the browser the picture is a download.

use super::{FuzzyArmApp, Notice};
use eframe::egui;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, channel};

/// What a picture shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Target {
    Window,
    Arm,
    /// A plot by its title (`position error e`).
    Plot(&'static str),
}

impl Target {
    fn name(self) -> String {
        match self {
            Target::Window => "window".into(),
            Target::Arm => "arm".into(),
            Target::Plot(title) => title.replace('\'', "-dot"),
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
    /// The screenshot is on its way; the region to keep, in points.
    Taken(Target, egui::Rect),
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
    /// The menu's entries last drawn (published to the page for the browser test).
    pub rects: Vec<(String, egui::Rect)>,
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
            rects: Vec::new(),
        }
    }
}

/// Why a picture was not made.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ExportError {
    #[error("no picture of the {0}: it is not shown")]
    NotShown(String),
    #[error("the picture could not be encoded as PNG: {0}")]
    Encode(String),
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
    pub fn solo_plot(&self) -> Option<usize> {
        match self.stage {
            Some(
                Stage::Labelled(Target::Plot(title), _) | Stage::Taken(Target::Plot(title), _),
            ) => super::plots_ui::PLOT_TITLES
                .iter()
                .position(|t| *t == title),
            _ => None,
        }
    }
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

/// The "Save PNG" menu of the top bar.
pub fn export_menu_ui(ui: &mut egui::Ui, app: &mut FuzzyArmApp) {
    let mut chosen = None;
    let titles: Vec<&'static str> = app.plots.drawn.iter().map(|(title, _)| *title).collect();
    let arm_shown = app.arm_view().rect.is_some();
    let mut rects = Vec::new();
    ui.add_enabled_ui(!app.export.busy(), |ui| {
        let response = ui
            .menu_button("Save PNG", |ui| {
                let mut entry = |ui: &mut egui::Ui, label: &str, target: Target| {
                    let response = ui.button(label);
                    rects.push((label.to_string(), response.rect));
                    if response.clicked() {
                        chosen = Some(target);
                        ui.close();
                    }
                };
                entry(ui, "whole window", Target::Window);
                if arm_shown {
                    entry(ui, "arm view", Target::Arm);
                }
                for title in titles {
                    entry(ui, title, Target::Plot(title));
                }
            })
            .response
            .on_hover_text(
                "a picture for a handout: the plots with axis labels, units and a legend, over \
                 the time window they show",
            );
        rects.push(("menu".to_string(), response.rect));
    });
    app.export.rects = rects;
    if let Some(target) = chosen {
        app.export.request(target);
        ui.ctx().request_repaint();
    }
}

impl FuzzyArmApp {
    /// At the end of a frame: moves an export on, and takes the screenshot of a labelled frame.
    pub(super) fn export_end_of_frame(&mut self, ctx: &egui::Context) {
        match self.export.stage {
            Some(Stage::Asked(target)) => {
                self.export.stage = Some(Stage::Labelled(target, SETTLING_FRAMES));
                ctx.request_repaint();
            }
            Some(Stage::Labelled(target, frames)) if frames > 0 => {
                self.export.stage = Some(Stage::Labelled(target, frames - 1));
                ctx.request_repaint();
            }
            Some(Stage::Labelled(target, _)) => {
                let region = match target {
                    Target::Window => Some(ctx.content_rect()),
                    Target::Arm => self.arm_view().rect,
                    Target::Plot(title) => self
                        .plots
                        .pictured
                        .iter()
                        .find(|(drawn, _)| *drawn == title)
                        .map(|(_, rect)| rect.expand(PLOT_MARGIN)),
                };
                let Some(region) = region else {
                    self.export.stage = None;
                    self.notice = Some(not_shown(target));
                    return;
                };
                let sender = self.export.sender.clone();
                ctx.send_viewport_cmd(egui::ViewportCommand::Screenshot(
                    egui::ScreenshotCallback::new(move |image| {
                        // The app is gone only when closing.
                        let _ = sender.send(image);
                    }),
                ));
                self.export.stage = Some(Stage::Taken(target, region));
                ctx.request_repaint();
            }
            Some(Stage::Taken(..)) | None => {}
        }
    }

    /// At the start of a frame: a screenshot that arrived is cropped, encoded and saved.
    pub(super) fn export_poll(&mut self, ctx: &egui::Context) {
        let Some(Stage::Taken(target, region)) = self.export.stage else {
            return;
        };
        let Some(image) = self.export.receiver.try_iter().last() else {
            ctx.request_repaint();
            return;
        };
        self.export.stage = None;
        // Within the image: region() indexes its pixels.
        let pixels_per_point = ctx.pixels_per_point();
        let whole = egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(image.size[0] as f32, image.size[1] as f32) / pixels_per_point,
        );
        let region = region.intersect(whole);
        if !(region.width() >= 1.0 && region.height() >= 1.0) {
            self.notice = Some(not_shown(target));
            return;
        }
        let picture = image.region(&region, Some(pixels_per_point));
        let file_name = format!(
            "{}-{}.png",
            super::io::file_stem(&self.config().name),
            super::io::file_stem(&target.name())
        );
        // A download's own failure is reported as one (AppError::Download), not as encoding.
        let outcome = encode_png(&picture)
            .map_err(super::error::AppError::Export)
            .and_then(|png| {
                if self.export.save {
                    super::io::save_bytes(&file_name, "image/png", png.clone())?;
                }
                self.export.last = Some(Exported {
                    file_name: file_name.clone(),
                    png,
                    size: picture.size,
                });
                Ok(())
            });
        self.notice = Some(match outcome {
            Ok(()) => Notice::Info(format!(
                "saved {file_name} ({} x {} pixels)",
                picture.size[0], picture.size[1]
            )),
            Err(error) => Notice::Error(error),
        });
    }
}

/// What the top bar says when the view to picture is not on the screen.
fn not_shown(target: Target) -> Notice {
    Notice::Error(super::error::AppError::Export(ExportError::NotShown(
        target.name(),
    )))
}

/// Frames drawn labelled before the picture is taken.
const SETTLING_FRAMES: u8 = 2;

/// Points kept around a plot: its title above, its axis labels beside and below.
const PLOT_MARGIN: f32 = 4.0;
