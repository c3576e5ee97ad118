//! What the app's and the CLI's tests share.
#![allow(clippy::unwrap_used, reason = "a test fails by panicking")]

/// The frames of a GIF as a viewer shows them (each drawn over the last), with their delays, ms.
pub fn gif_frames(bytes: &[u8]) -> Vec<(image::RgbaImage, u32)> {
    use image::AnimationDecoder;
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(bytes)).unwrap();
    decoder
        .into_frames()
        .collect_frames()
        .unwrap()
        .into_iter()
        .map(|frame| {
            let (numerator, denominator) = frame.delay().numer_denom_ms();
            (frame.into_buffer(), numerator / denominator)
        })
        .collect()
}
