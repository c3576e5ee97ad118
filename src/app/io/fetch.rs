//! Fetching a URL in the page: a lesson's text, a robot's mesh.

use crate::app::lang::tr;
use wasm_bindgen::JsCast as _;
use wasm_bindgen_futures::JsFuture;

/// What the browser said of a failed request.
fn describe(error: wasm_bindgen::JsValue) -> String {
    error
        .dyn_ref::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .or_else(|| error.as_string())
        .unwrap_or_else(|| tr!("lab-fetch-refused"))
}

/// A URL's answer, fetched past the browser's cache where `fresh` (a teacher's edit shows on
/// reload), else as the cache has it.
async fn response(url: &str, fresh: bool) -> Result<web_sys::Response, String> {
    let window = web_sys::window().ok_or_else(|| tr!("lab-fetch-no-window"))?;
    let init = web_sys::RequestInit::new();
    if fresh {
        init.set_cache(web_sys::RequestCache::NoCache);
    }
    let response = JsFuture::from(window.fetch_with_str_and_init(url, &init))
        .await
        .map_err(describe)?;
    let response: web_sys::Response = response.dyn_into().map_err(|_| tr!("lab-fetch-not-http"))?;
    if !response.ok() {
        return Err(format!(
            "HTTP {} {}",
            response.status(),
            response.status_text()
        ));
    }
    Ok(response)
}

/// A URL's text, fetched past the browser's cache.
pub async fn text(url: &str) -> Result<String, String> {
    let response = response(url, true).await?;
    let text = JsFuture::from(response.text().map_err(describe)?)
        .await
        .map_err(describe)?;
    text.as_string().ok_or_else(|| tr!("lab-fetch-not-text"))
}

/// A URL's bytes, as the browser's cache has them (a shipped file changes with the app).
pub async fn bytes(url: &str) -> Result<Vec<u8>, String> {
    let response = response(url, false).await?;
    let buffer = JsFuture::from(response.array_buffer().map_err(describe)?)
        .await
        .map_err(describe)?;
    Ok(js_sys::Uint8Array::new(&buffer).to_vec())
}
