//! `fuzzyarm video`: a clip of a run as an animated GIF, drawn offscreen by the app's own views
//! and recorded by the app's own Record, so frame k shows the runs at t0 + k / fps.

use super::common::Scenario;
use anyhow::{Result, bail};
use std::path::PathBuf;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scenario: Scenario,
    /// The views, as the page's `#embed=` list: `arm` and plots by name (`fuzzyarm preset
    /// list` names the plots too).
    #[arg(long, default_value = "arm,error,torque")]
    views: String,
    /// Simulated seconds of the clip.
    #[arg(long, default_value_t = 10.0)]
    seconds: f64,
    /// Frames per simulated second: 5, 10, 20, 25 or 50.
    #[arg(long, default_value_t = 25)]
    fps: u32,
    /// The clip's size, WIDTHxHEIGHT pixels: the views' (the drawing is taller by the bar).
    #[arg(long, default_value = "1280x720", value_parser = parse_size)]
    size: (u32, u32),
    /// The simulated time of the first frame, s.
    #[arg(long, default_value_t = 0.0)]
    from: f64,
    /// The GIF.
    #[arg(long)]
    out: PathBuf,
}

fn parse_size(text: &str) -> std::result::Result<(u32, u32), String> {
    let bad = || format!("expected WIDTHxHEIGHT in pixels, each 64 to 4096, got '{text}'");
    let (width, height) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let side = |s: &str| {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|n| (64..=4096).contains(n))
    };
    match (side(width), side(height)) {
        (Some(width), Some(height)) => Ok((width, height)),
        _ => Err(bad()),
    }
}

#[cfg(feature = "app")]
pub fn run(args: &Args) -> Result<()> {
    use anyhow::{Context, anyhow};
    use fuzzyarm::app::error::{Notice, VideoError};
    use fuzzyarm::app::{FuzzyArmApp, embed::Embed, video::Clip};
    use fuzzyarm::render::{arm_view, offscreen::Offscreen};
    use fuzzyarm::view::View;

    let config = args.scenario.load()?;
    let clip = Clip {
        seconds: args.seconds,
        fps: args.fps,
    };
    clip.check()?;
    let embed = Embed::parse(&args.views)?;
    // Before a device is made: a clip needs the arm or a plot.
    if !embed
        .views
        .iter()
        .any(|view| matches!(view, View::Arm | View::Plot(_)))
    {
        return Err(VideoError::NothingShown.into());
    }
    if !(args.from >= 0.0 && args.from.is_finite()) {
        bail!("--from must be a time >= 0 s, got {}", args.from);
    }
    let (width, height) = args.size;
    let mut offscreen = Offscreen::new(width, height)?;
    arm_view::register(offscreen.render_state());
    let dt = config.simulation.dt;
    let name = config.name.clone();
    let mut app = FuzzyArmApp::with_config(config, &name)?;
    app.set_embed(Some(embed));
    app.set_playing(false);
    app.views_mut().arm.gpu = true;
    app.video_mut().save = false;
    app.step_exact((args.from / dt).round() as u64);
    let ctx = eframe::egui::Context::default();
    lay_out_views(&mut offscreen, &ctx, &mut app, args.size)?;
    app.record(clip)?;
    let frames = clip.frames();
    let bar = indicatif::ProgressBar::new(frames as u64);
    // Each frame is drawn a few times (settling, the screenshot's arrival); more than ten per
    // frame means the recording is stuck.
    let most = 10 * frames + 20;
    let mut drawn = 0;
    while app.video().recording() {
        if drawn > most {
            bail!("the recording made no progress after {drawn} drawings");
        }
        offscreen.frame(&ctx, drawn as f64 / 60.0, |ui| app.offscreen_frame(ui))?;
        drawn += 1;
        bar.set_position(app.video().progress().map_or(frames, |(k, _)| k) as u64);
    }
    bar.finish_and_clear();
    if let Some(Notice::Error(error)) = app.notice() {
        bail!("{error}");
    }
    let recorded = app
        .video()
        .last
        .as_ref()
        .ok_or_else(|| anyhow!("no clip was recorded"))?;
    std::fs::write(&args.out, &recorded.gif)
        .with_context(|| format!("cannot write {}", args.out.display()))?;
    if let Some(Notice::Info(message)) = app.notice() {
        println!("{message}");
    }
    println!(
        "wrote {} ({} bytes)",
        args.out.display(),
        recorded.gif.len()
    );
    Ok(())
}

/// Lays the views out before the clip starts: the drawing grows by what the bar takes, so the
/// views (what a clip records) are `width` x `height` pixels.
#[cfg(feature = "app")]
fn lay_out_views(
    offscreen: &mut fuzzyarm::render::offscreen::Offscreen,
    ctx: &eframe::egui::Context,
    app: &mut fuzzyarm::app::FuzzyArmApp,
    (width, height): (u32, u32),
) -> Result<()> {
    let mut drawing = (width, height);
    // The second frame is at the grown size; a third would see the same bar.
    for _ in 0..3 {
        offscreen.set_size(drawing.0, drawing.1);
        offscreen.frame(ctx, 0.0, |ui| app.offscreen_frame(ui))?;
        let views = app
            .rects()
            .get("views")
            .ok_or_else(|| anyhow::anyhow!("the views were not drawn"))?;
        let drawn = (views.width().round() as u32, views.height().round() as u32);
        if drawn == (width, height) {
            return Ok(());
        }
        drawing = (
            (drawing.0 + width).saturating_sub(drawn.0),
            (drawing.1 + height).saturating_sub(drawn.1),
        );
    }
    bail!("the views could not be laid out at {width}x{height} pixels")
}

#[cfg(not(feature = "app"))]
pub fn run(_args: &Args) -> Result<()> {
    bail!("this build has no app (built without the `app` feature): it cannot draw a video")
}
