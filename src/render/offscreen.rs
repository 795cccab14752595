//! Rendering without a window: into a texture, read back to memory, written as PNG.
//! The same [`Renderer`] draws inside the sandbox; the colour format (`Rgba8UnormSrgb`,
//! sRGB like the window's surface) makes both look the same.

use super::camera::Camera;
use super::draw::DrawList;
use super::gpu::{Gpu, RenderError};
use super::renderer::Renderer;
use super::target::{FORMAT, Target, samples_for};
use std::path::Path;

/// Largest image side accepted, px.
pub const MAX_SIDE: u32 = 8192;

/// An RGBA8 image, rows top to bottom, sRGB.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Image {
    /// Width, px.
    pub width: u32,
    /// Height, px.
    pub height: u32,
    /// `width * height * 4` bytes.
    pub rgba: Vec<u8>,
}

impl Image {
    /// The pixel at `(x, y)` (clamped to the image).
    #[must_use]
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let x = x.min(self.width.saturating_sub(1)) as usize;
        let y = y.min(self.height.saturating_sub(1)) as usize;
        let i = 4 * (y * self.width as usize + x);
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }

    /// Writes the image as PNG.
    ///
    /// # Errors
    /// The file cannot be created or written.
    pub fn write_png(&self, path: &Path) -> std::io::Result<()> {
        let file = std::fs::File::create(path)?;
        let mut enc = png::Encoder::new(std::io::BufWriter::new(file), self.width, self.height);
        enc.set_color(png::ColorType::Rgba);
        enc.set_depth(png::BitDepth::Eight);
        enc.set_source_srgb(png::SrgbRenderingIntent::Perceptual);
        let mut w = enc.write_header().map_err(std::io::Error::other)?;
        w.write_image_data(&self.rgba)
            .map_err(std::io::Error::other)?;
        w.finish().map_err(std::io::Error::other)
    }

    /// Reads an RGBA8 PNG (for golden-image tests).
    ///
    /// # Errors
    /// The file is missing or not an 8-bit RGBA PNG.
    pub fn read_png(path: &Path) -> std::io::Result<Self> {
        let file = std::io::BufReader::new(std::fs::File::open(path)?);
        let mut reader = png::Decoder::new(file)
            .read_info()
            .map_err(std::io::Error::other)?;
        let size = reader
            .output_buffer_size()
            .ok_or_else(|| std::io::Error::other("PNG too large"))?;
        let mut buf = vec![0; size];
        let info = reader.next_frame(&mut buf).map_err(std::io::Error::other)?;
        if info.color_type != png::ColorType::Rgba || info.bit_depth != png::BitDepth::Eight {
            return Err(std::io::Error::other("not an 8-bit RGBA PNG"));
        }
        buf.truncate(info.buffer_size());
        Ok(Self {
            width: info.width,
            height: info.height,
            rgba: buf,
        })
    }
}

/// A device with a renderer, for drawing images.
pub struct Offscreen {
    /// The device.
    pub gpu: Gpu,
    /// The pipelines.
    pub renderer: Renderer,
}

impl Offscreen {
    /// A headless device on any adapter, with 4x MSAA where the adapter supports it.
    ///
    /// # Errors
    /// No adapter or device.
    pub fn new() -> Result<Self, RenderError> {
        Self::with_backends(wgpu::Backends::all())
    }

    /// As [`Offscreen::new`] on the given backends only.
    ///
    /// # Errors
    /// No adapter or device.
    pub fn with_backends(backends: wgpu::Backends) -> Result<Self, RenderError> {
        let gpu = Gpu::headless(backends)?;
        let renderer = Renderer::new(&gpu.device, FORMAT, samples_for(&gpu.adapter));
        Ok(Self { gpu, renderer })
    }

    /// Draws `draw` seen by `camera` into a `width` x `height` image.
    ///
    /// # Errors
    /// A size out of range, or a failed read-back.
    pub fn render(
        &mut self,
        draw: &DrawList,
        camera: &Camera,
        width: u32,
        height: u32,
    ) -> Result<Image, RenderError> {
        self.render_with(draw, camera, width, height, |_, _, _, _| Vec::new())
    }

    /// As [`Offscreen::render`], with `after` recording more draws into the resolved
    /// image (its view) after the scene; the command buffers it returns are submitted
    /// first (egui-wgpu's buffer uploads).
    ///
    /// # Errors
    /// A size out of range, or a failed read-back.
    pub fn render_with(
        &mut self,
        draw: &DrawList,
        camera: &Camera,
        width: u32,
        height: u32,
        after: impl FnOnce(
            &wgpu::Device,
            &wgpu::Queue,
            &mut wgpu::CommandEncoder,
            &wgpu::TextureView,
        ) -> Vec<wgpu::CommandBuffer>,
    ) -> Result<Image, RenderError> {
        if width == 0 || height == 0 || width > MAX_SIDE || height > MAX_SIDE {
            return Err(RenderError::Input(format!(
                "image size {width}x{height} is out of range: each side must be in 1..={MAX_SIDE} px"
            )));
        }
        let device = &self.gpu.device;
        let queue = &self.gpu.queue;
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let target = Target::new(
            device,
            width,
            height,
            self.renderer.samples,
            wgpu::TextureUsages::COPY_SRC,
            false,
        );
        let aspect = width as f32 / height as f32;
        self.renderer
            .prepare(device, queue, draw, camera.view_proj(aspect), camera.eye());
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("frame"),
        });
        target.encode(&mut encoder, &self.renderer);
        let extra = after(device, queue, &mut encoder, &target.resolved_view);
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let row = 4 * width;
        let padded = row.div_ceil(align) * align;
        let readback = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &target.resolved,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(height),
                },
            },
            size,
        );
        queue.submit(extra.into_iter().chain([encoder.finish()]));
        let (tx, rx) = std::sync::mpsc::channel();
        readback.map_async(wgpu::MapMode::Read, .., move |r| {
            let _ = tx.send(r);
        });
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        rx.recv()
            .map_err(|e| RenderError::Readback(e.to_string()))?
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        let mut rgba = Vec::with_capacity((row * height) as usize);
        {
            let data = readback
                .get_mapped_range(..)
                .map_err(|e| RenderError::Readback(e.to_string()))?;
            for y in 0..height as usize {
                let start = y * padded as usize;
                rgba.extend_from_slice(&data[start..start + row as usize]);
            }
        }
        readback.unmap();
        Ok(Image {
            width,
            height,
            rgba,
        })
    }
}
