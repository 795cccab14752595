//! The screen-space layer ([`super::annotate`]) painted by egui into the view's own
//! resolved image: an egui context of its own lays the layer out and tessellates it, and
//! egui-wgpu records it into a colour target after the 3D pass. `tracksteer render` uses a
//! one-frame pass for each figure; the sandbox keeps one for the window's life and paints
//! the layer only when the view's image is redrawn, so that a frame in which nothing in
//! the view changed composites one image and paints no text (BENCHMARKS.md, "Issue 11,
//! session 7").

use super::annotate::{self, Layer};
use super::camera::Camera;
use super::target::FORMAT;

/// An egui context and an egui-wgpu renderer for the layer, drawing into [`FORMAT`].
pub struct LayerPass {
    ctx: egui::Context,
    renderer: egui_wgpu::Renderer,
}

impl LayerPass {
    /// A pass for targets of [`FORMAT`] on `device`.
    #[must_use]
    pub fn new(device: &wgpu::Device) -> Self {
        Self {
            ctx: egui::Context::default(),
            renderer: egui_wgpu::Renderer::new(
                device,
                FORMAT,
                egui_wgpu::RendererOptions::PREDICTABLE,
            ),
        }
    }

    /// Paints `layer` seen by `camera` over `view`, an image of `size_px` pixels at
    /// `pixels_per_point` (text sizes are in points), recording into `encoder`. Returns the
    /// command buffers to submit before `encoder` (egui-wgpu's uploads).
    #[expect(
        clippy::too_many_arguments,
        reason = "the GPU handles, the target and what to paint on it"
    )]
    pub fn encode(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        view: &wgpu::TextureView,
        size_px: [u32; 2],
        pixels_per_point: f32,
        camera: &Camera,
        layer: &Layer<'_>,
    ) -> Vec<wgpu::CommandBuffer> {
        let ppp = pixels_per_point.max(0.1);
        let size = egui::vec2(size_px[0] as f32 / ppp, size_px[1] as f32 / ppp);
        let rect = egui::Rect::from_min_size(egui::Pos2::ZERO, size);
        let mut raw = egui::RawInput {
            screen_rect: Some(rect),
            ..Default::default()
        };
        raw.viewports.insert(
            egui::ViewportId::ROOT,
            egui::ViewportInfo {
                native_pixels_per_point: Some(ppp),
                ..Default::default()
            },
        );
        let mut out = self.ctx.run_ui(raw, |ui| {
            annotate::paint(ui, rect, camera, layer);
        });
        let mut textures = std::mem::take(&mut out.textures_delta);
        for (id, deltas) in &textures.set {
            for delta in deltas {
                self.renderer.update_texture(device, queue, *id, delta);
            }
        }
        let prims = self.ctx.tessellate(out.shapes, out.pixels_per_point);
        let screen = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size_px,
            pixels_per_point: out.pixels_per_point,
        };
        let extra = self
            .renderer
            .update_buffers(device, queue, encoder, &prims, &screen);
        {
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("view text"),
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
            self.renderer.render(&mut pass, &prims, &screen);
        }
        for id in &textures.free {
            self.renderer.free_texture(id);
        }
        // Every delta is applied above (egui checks that none is dropped unapplied).
        textures.clear();
        extra
    }
}
