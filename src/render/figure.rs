//! A figure: the 3D image with the screen-space layer ([`super::annotate`]) painted over
//! it by egui offscreen (egui-wgpu into the renderer's own target), so `tracksteer render`
//! and the sandbox's "export view" show the same labels, legend and caption as the
//! sandbox's view.

use super::annotate::{self, Layer};
use super::camera::Camera;
use super::draw::DrawList;
use super::gpu::RenderError;
use super::offscreen::{Image, Offscreen};
use super::target::FORMAT;

/// Points per pixel of a figure `height` px tall: text sized for a 720 px frame, scaled
/// with the frame (a 2160 px export has three times larger text), never below 1.
#[must_use]
pub fn pixels_per_point(height: u32) -> f32 {
    (height as f32 / 720.0).max(1.0)
}

impl Offscreen {
    /// Draws `draw` seen by `camera` into a `width` x `height` image with `layer`
    /// painted over it (`None`: the bare scene, as [`Offscreen::render`]).
    ///
    /// # Errors
    /// A size out of range, or a failed read-back.
    pub fn render_figure(
        &mut self,
        draw: &DrawList,
        camera: &Camera,
        width: u32,
        height: u32,
        layer: Option<&Layer<'_>>,
    ) -> Result<Image, RenderError> {
        let Some(layer) = layer else {
            return self.render(draw, camera, width, height);
        };
        let ppp = pixels_per_point(height);
        let size = egui::vec2(width as f32 / ppp, height as f32 / ppp);
        let ctx = egui::Context::default();
        let mut raw = egui::RawInput {
            screen_rect: Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size)),
            ..Default::default()
        };
        raw.viewports.insert(
            egui::ViewportId::ROOT,
            egui::ViewportInfo {
                native_pixels_per_point: Some(ppp),
                ..Default::default()
            },
        );
        let out = ctx.run_ui(raw, |ui| {
            let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
            annotate::paint(ui, rect, camera, layer);
        });
        let mut out = out;
        let mut textures = std::mem::take(&mut out.textures_delta);
        let prims = ctx.tessellate(out.shapes, out.pixels_per_point);
        let device = &self.gpu.device;
        let queue = &self.gpu.queue;
        let mut egui_renderer =
            egui_wgpu::Renderer::new(device, FORMAT, egui_wgpu::RendererOptions::PREDICTABLE);
        for (id, deltas) in textures.set.drain() {
            for delta in &deltas {
                egui_renderer.update_texture(device, queue, id, delta);
            }
        }
        // Nothing is freed in a one-frame context; the renderer is dropped after the frame.
        textures.clear();
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: [width, height],
            pixels_per_point: out.pixels_per_point,
        };
        self.render_with(
            draw,
            camera,
            width,
            height,
            |device, queue, encoder, view| {
                let extra = egui_renderer.update_buffers(device, queue, encoder, &prims, &screen);
                let mut pass = encoder
                    .begin_render_pass(&wgpu::RenderPassDescriptor {
                        label: Some("figure text"),
                        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                            view,
                            depth_slice: None,
                            resolve_target: None,
                            ops: wgpu::Operations {
                                load: wgpu::LoadOp::Load,
                                store: wgpu::StoreOp::Store,
                            },
                        })],
                        depth_stencil_attachment: None,
                        timestamp_writes: None,
                        occlusion_query_set: None,
                        multiview_mask: None,
                    })
                    .forget_lifetime();
                egui_renderer.render(&mut pass, &prims, &screen);
                extra
            },
        )
    }
}
