//! A figure: the 3D image with the screen-space layer ([`super::annotate`]) painted over
//! it by egui offscreen ([`super::layer_pass`], egui-wgpu into the renderer's own target), so `tracksteer render`
//! and the sandbox's "export view" show the same labels, legend and caption as the
//! sandbox's view.

use super::annotate::Layer;
use super::camera::Camera;
use super::draw::DrawList;
use super::gpu::RenderError;
use super::layer_pass::LayerPass;
use super::offscreen::{Image, Offscreen};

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
        let mut pass = LayerPass::new(&self.gpu.device);
        self.render_with(
            draw,
            camera,
            width,
            height,
            |device, queue, encoder, view| {
                pass.encode(
                    device,
                    queue,
                    encoder,
                    view,
                    [width, height],
                    ppp,
                    camera,
                    layer,
                )
            },
        )
    }
}
