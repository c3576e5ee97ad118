//! egui without a window: frames run on a context of a given size and painted by egui_wgpu into
//! a texture, the way eframe paints the window, and read back for the frame's screenshot
//! requests. `fuzzyarm video` draws the app's own views through it (the arm view's pipelines
//! included), on a software rasteriser where there is no GPU.

use eframe::egui;
use eframe::egui_wgpu::{self, RenderState, ScreenDescriptor, wgpu};
use std::sync::Arc;

/// Longest wait for the device, s: lavapipe takes long on a large frame, but never this long.
const WAIT_SECONDS: u64 = 60;

#[derive(Debug, thiserror::Error)]
pub enum OffscreenError {
    #[error("no wgpu adapter to draw offscreen (install mesa-vulkan-drivers for lavapipe): {0}")]
    NoAdapter(String),
    #[error("the offscreen device failed: {0}")]
    Device(String),
}

pub struct Offscreen {
    render_state: RenderState,
    /// The frame's size, points (one pixel each).
    size: egui::Vec2,
}

impl Offscreen {
    /// A device preferring a software rasteriser (the same picture on every machine), painting
    /// `width` x `height` pixels.
    pub fn new(width: u32, height: u32) -> Result<Self, OffscreenError> {
        let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
        setup.native_adapter_selector = Some(Arc::new(|adapters, _surface| {
            let mut adapters: Vec<&wgpu::Adapter> = adapters.iter().collect();
            adapters.sort_by_key(|a| match a.get_info().device_type {
                wgpu::DeviceType::Cpu => 0,
                wgpu::DeviceType::DiscreteGpu => 1,
                _ => 2,
            });
            adapters
                .first()
                .map(|a| (*a).clone())
                .ok_or_else(|| "no adapter".to_owned())
        }));
        let setup = egui_wgpu::WgpuSetup::CreateNew(setup);
        let instance = pollster::block_on(setup.new_instance());
        let render_state = pollster::block_on(RenderState::create(
            &egui_wgpu::WgpuConfiguration {
                wgpu_setup: setup,
                ..Default::default()
            },
            &instance,
            None,
            egui_wgpu::RendererOptions::PREDICTABLE,
        ))
        .map_err(|e| OffscreenError::NoAdapter(e.to_string()))?;
        Ok(Self {
            render_state,
            size: egui::vec2(width as f32, height as f32),
        })
    }

    /// Paints `width` x `height` pixels from the next frame on.
    pub fn set_size(&mut self, width: u32, height: u32) {
        self.size = egui::vec2(width as f32, height as f32);
    }

    pub fn render_state(&self) -> &RenderState {
        &self.render_state
    }

    /// Runs one frame at input time `time` (s), takes its textures, and answers its screenshot
    /// requests with its picture (painted only when one is asked for).
    pub fn frame(
        &mut self,
        ctx: &egui::Context,
        time: f64,
        run_ui: impl FnMut(&mut egui::Ui),
    ) -> Result<(), OffscreenError> {
        let max_texture_side = self.render_state.device.limits().max_texture_dimension_2d;
        let input = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, self.size)),
            time: Some(time),
            max_texture_side: Some(max_texture_side as usize),
            ..Default::default()
        };
        let mut output = ctx.run_ui(input, run_ui);
        let requests: Vec<egui::ScreenshotCallback> = output
            .viewport_output
            .values_mut()
            .flat_map(|viewport| std::mem::take(&mut viewport.commands))
            .filter_map(|command| match command {
                egui::ViewportCommand::Screenshot(callback) => Some(callback),
                _ => None,
            })
            .collect();
        // egui checks that every texture change is taken: drained here, freed after painting.
        let mut delta = std::mem::take(&mut output.textures_delta);
        {
            let mut renderer = self.render_state.renderer.write();
            for (id, images) in delta.set.drain() {
                for image in &images {
                    renderer.update_texture(
                        &self.render_state.device,
                        &self.render_state.queue,
                        id,
                        image,
                    );
                }
            }
        }
        let painted = if requests.is_empty() {
            Ok(())
        } else {
            self.paint(ctx, &output).map(|image| {
                let image = Arc::new(image);
                for request in requests {
                    request.complete(Arc::clone(&image));
                }
            })
        };
        let mut renderer = self.render_state.renderer.write();
        for id in delta.free.drain() {
            renderer.free_texture(&id);
        }
        painted
    }

    /// The frame's shapes painted into a texture and read back.
    fn paint(
        &self,
        ctx: &egui::Context,
        output: &egui::FullOutput,
    ) -> Result<egui::ColorImage, OffscreenError> {
        let (device, queue) = (&self.render_state.device, &self.render_state.queue);
        let pixels_per_point = ctx.pixels_per_point();
        let size = self.size * pixels_per_point;
        let screen = ScreenDescriptor {
            pixels_per_point,
            size_in_pixels: [size.x.round() as u32, size.y.round() as u32],
        };
        let [width, height] = screen.size_in_pixels;
        let primitives = ctx.tessellate(output.shapes.clone(), pixels_per_point);
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("fuzzyarm offscreen"),
        });
        let mut renderer = self.render_state.renderer.write();
        let user_buffers =
            renderer.update_buffers(device, queue, &mut encoder, &primitives, &screen);
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("fuzzyarm offscreen frame"),
            size: wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: self.render_state.target_format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("fuzzyarm offscreen pass"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &view,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                        depth_slice: None,
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            renderer.render(&mut pass, &primitives, &screen);
        }
        read_back(&self.render_state, encoder, user_buffers, &texture)
    }
}

/// The texture's pixels, after the frame's commands (`encoder`, `user_buffers`) have run.
fn read_back(
    render_state: &RenderState,
    mut encoder: wgpu::CommandEncoder,
    user_buffers: Vec<wgpu::CommandBuffer>,
    texture: &wgpu::Texture,
) -> Result<egui::ColorImage, OffscreenError> {
    let (device, queue) = (&render_state.device, &render_state.queue);
    let [width, height] = [texture.width(), texture.height()];
    // Rows are padded to wgpu's copy alignment.
    let row = width as usize * 4;
    let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT as usize;
    let padded_row = row.div_ceil(align) * align;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("fuzzyarm offscreen readback"),
        size: (padded_row * height as usize) as u64,
        usage: wgpu::BufferUsages::MAP_READ | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded_row as u32),
                rows_per_image: None,
            },
        },
        texture.size(),
    );
    let submission = queue.submit(
        user_buffers
            .into_iter()
            .chain(std::iter::once(encoder.finish())),
    );
    let (sender, receiver) = std::sync::mpsc::channel();
    buffer
        .slice(..)
        .map_async(wgpu::MapMode::Read, move |mapped| drop(sender.send(mapped)));
    device
        .poll(wgpu::PollType::Wait {
            submission_index: Some(submission),
            timeout: Some(std::time::Duration::from_secs(WAIT_SECONDS)),
        })
        .map_err(|e| OffscreenError::Device(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| OffscreenError::Device(e.to_string()))?
        .map_err(|e| OffscreenError::Device(e.to_string()))?;
    let bgra = matches!(
        render_state.target_format,
        wgpu::TextureFormat::Bgra8Unorm | wgpu::TextureFormat::Bgra8UnormSrgb
    );
    let mapped = buffer
        .slice(..)
        .get_mapped_range()
        .map_err(|e| OffscreenError::Device(e.to_string()))?;
    let mut rgba = Vec::with_capacity(row * height as usize);
    for line in mapped.chunks_exact(padded_row) {
        for pixel in line[..row].chunks_exact(4) {
            if bgra {
                rgba.extend_from_slice(&[pixel[2], pixel[1], pixel[0], pixel[3]]);
            } else {
                rgba.extend_from_slice(pixel);
            }
        }
    }
    // Opaque: the frame is cleared to black under the panels.
    Ok(egui::ColorImage::from_rgba_unmultiplied(
        [width as usize, height as usize],
        &rgba,
    ))
}
