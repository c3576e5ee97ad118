//! fuzzyarm's binary. Natively: without a subcommand the interactive app opens, with one it is
//! the batch CLI. On wasm32: the app in the page's canvas.

#[cfg(not(target_arch = "wasm32"))]
mod cli;
#[cfg(not(target_arch = "wasm32"))]
mod figures;
#[cfg(not(target_arch = "wasm32"))]
mod report;

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use clap::Parser;
    let parsed = cli::Cli::parse();
    let outcome = match parsed.command {
        Some(command) => cli::run(command),
        None => run_app(),
    };
    match outcome {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(error) => {
            // One clear message for the user; no backtrace for their mistakes.
            eprintln!("error: {error:#}");
            std::process::ExitCode::from(2)
        }
    }
}

#[cfg(all(not(target_arch = "wasm32"), feature = "app"))]
fn run_app() -> anyhow::Result<()> {
    env_logger::init();
    let options = eframe::NativeOptions {
        viewport: eframe::egui::ViewportBuilder::default()
            .with_title("fuzzyarm")
            .with_inner_size([1400.0, 900.0])
            .with_min_inner_size([900.0, 600.0])
            .with_icon(
                eframe::icon_data::from_png_bytes(include_bytes!("../assets/icon-256.png"))
                    .unwrap_or_default(),
            ),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    eframe::run_native(
        "fuzzyarm",
        options,
        Box::new(|cc| Ok(Box::new(fuzzyarm::app::FuzzyArmApp::new(cc)))),
    )
    .map_err(|e| anyhow::anyhow!("the app could not start: {e}"))
}

#[cfg(all(not(target_arch = "wasm32"), not(feature = "app")))]
fn run_app() -> anyhow::Result<()> {
    anyhow::bail!(
        "this build has no app (built without the `app` feature); run `fuzzyarm --help` for the CLI"
    )
}

#[cfg(target_arch = "wasm32")]
fn main() {
    use eframe::wasm_bindgen::JsCast as _;
    eframe::WebLogger::init(log::LevelFilter::Info).ok();
    let options = eframe::WebOptions::default();
    let runner = eframe::WebRunner::new();
    // After eframe's own hook (installed by WebRunner::new): also say it on the page.
    let eframe_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        eframe_hook(info);
        if let Some(element) = web_sys::window()
            .and_then(|w| w.document())
            .and_then(|d| d.get_element_by_id("loading_text"))
        {
            element.set_class_name("message error");
            element.set_text_content(Some(&format!(
                "fuzzyarm crashed: {info}. Reload the page; see the developer console for details."
            )));
        }
    }));
    wasm_bindgen_futures::spawn_local(async move {
        let Some(document) = web_sys::window().and_then(|w| w.document()) else {
            log::error!("fuzzyarm needs a browser window with a document");
            return;
        };
        let Some(canvas) = document
            .get_element_by_id("the_canvas_id")
            .and_then(|element| element.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            let message = "fuzzyarm could not start: the page has no <canvas id=\"the_canvas_id\">";
            log::error!("{message}");
            if let Some(loading) = document.get_element_by_id("loading_text") {
                loading.set_text_content(Some(message));
            }
            return;
        };
        let started = runner
            .start(
                canvas,
                options,
                Box::new(|cc| Ok(Box::new(fuzzyarm::app::FuzzyArmApp::new(cc)))),
            )
            .await;
        if let Some(loading) = document.get_element_by_id("loading_text") {
            match started {
                Ok(()) => loading.remove(),
                Err(error) => {
                    loading.set_inner_html(&format!(
                        "<p>fuzzyarm could not start: {error:?}</p><p>It needs WebAssembly and WebGL2 or WebGPU.</p>"
                    ));
                    log::error!("fuzzyarm could not start: {error:?}");
                }
            }
        }
    });
}
