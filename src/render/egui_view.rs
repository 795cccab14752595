//! The 3D view inside egui, after egui's `custom3d_wgpu` demo and the Rerun viewer: the
//! GPU objects live in egui-wgpu's `callback_resources`; each frame a small callback value
//! carries the draw list and the camera. In `prepare` the view is drawn offscreen into its
//! own multisampled colour and depth target ([`Target`], the same path as
//! `tracksteer render`); in `paint` that image is composited into egui's pass.

use std::sync::Arc;

use super::camera::Camera;
use super::draw::DrawList;
use super::renderer::Renderer;
use super::target::{FORMAT, Target, samples_for};

/// What the view keeps between frames (stored in egui-wgpu's callback resources).
pub struct ViewResources {
    renderer: Renderer,
    target: Option<Target>,
    composite: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    bind_group: Option<wgpu::BindGroup>,
    /// What the target holds now: the draw list, camera and size it was drawn with (a
    /// repaint that changes none of them, such as a hover or a tooltip, draws nothing).
    drawn: Option<(Arc<DrawList>, Camera, [u32; 2])>,
}

impl ViewResources {
    /// Pipelines for egui's target format `egui_format` on `adapter`, with the MSAA of the
    /// offscreen renderer (4x where supported).
    #[must_use]
    pub fn new(
        device: &wgpu::Device,
        adapter: &wgpu::Adapter,
        egui_format: wgpu::TextureFormat,
    ) -> Self {
        Self::with_samples(device, egui_format, samples_for(adapter))
    }

    /// Pipelines for egui's target format `egui_format` drawing with `samples` MSAA
    /// samples (1, or a count the adapter supports for the view's format).
    #[must_use]
    pub fn with_samples(
        device: &wgpu::Device,
        egui_format: wgpu::TextureFormat,
        samples: u32,
    ) -> Self {
        let renderer = Renderer::new(device, FORMAT, samples);
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("composite"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/composite.wgsl").into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("composite"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("composite"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let entry = if egui_format.is_srgb() {
            "fs_srgb_target"
        } else {
            "fs_unorm_target"
        };
        let composite = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("composite"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                buffers: &[],
            },
            primitive: wgpu::PrimitiveState::default(),
            depth_stencil: None,
            multisample: wgpu::MultisampleState::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some(entry),
                compilation_options: wgpu::PipelineCompilationOptions::default(),
                targets: &[Some(wgpu::ColorTargetState {
                    format: egui_format,
                    blend: None,
                    write_mask: wgpu::ColorWrites::ALL,
                })],
            }),
            multiview_mask: None,
            cache: None,
        });
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("composite"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Self {
            renderer,
            target: None,
            composite,
            layout,
            sampler,
            bind_group: None,
            drawn: None,
        }
    }

    /// Installs the view's resources into an egui-wgpu render state (once, at start-up),
    /// with the offscreen renderer's MSAA.
    pub fn install(state: &egui_wgpu::RenderState) {
        Self::install_with_samples(state, samples_for(&state.adapter));
    }

    /// Installs the view's resources drawing with `samples` MSAA samples.
    pub fn install_with_samples(state: &egui_wgpu::RenderState, samples: u32) {
        let res = Self::with_samples(&state.device, state.target_format, samples);
        state.renderer.write().callback_resources.insert(res);
    }

    fn ensure_target(&mut self, device: &wgpu::Device, width: u32, height: u32) {
        if self
            .target
            .as_ref()
            .is_some_and(|t| t.size == [width, height])
        {
            return;
        }
        let t = Target::new(
            device,
            width,
            height,
            self.renderer.samples,
            wgpu::TextureUsages::TEXTURE_BINDING,
        );
        self.bind_group = Some(device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("composite"),
            layout: &self.layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&t.resolved_view),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: wgpu::BindingResource::Sampler(&self.sampler),
                },
            ],
        }));
        self.target = Some(t);
    }
}

/// One frame of the view: the draw list, the camera and the view's size in pixels.
pub struct ViewCallback {
    /// What to draw.
    pub draw: Arc<DrawList>,
    /// From where.
    pub camera: Camera,
    /// Size of the view in physical pixels.
    pub size_px: [u32; 2],
}

impl ViewCallback {
    /// Adds the view to `ui` filling `rect` (points).
    pub fn show(ui: &egui::Ui, rect: egui::Rect, draw: Arc<DrawList>, camera: Camera) {
        let ppp = ui.ctx().pixels_per_point();
        let size_px = [
            (rect.width() * ppp).round().max(1.0) as u32,
            (rect.height() * ppp).round().max(1.0) as u32,
        ];
        ui.painter().add(egui_wgpu::Callback::new_paint_callback(
            rect,
            Self {
                draw,
                camera,
                size_px,
            },
        ));
    }
}

impl egui_wgpu::CallbackTrait for ViewCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<ViewResources>() else {
            return Vec::new();
        };
        let [w, h] = self.size_px;
        if res.drawn.as_ref().is_some_and(|(d, c, size)| {
            Arc::ptr_eq(d, &self.draw) && *c == self.camera && *size == self.size_px
        }) && res.target.is_some()
        {
            return Vec::new();
        }
        res.ensure_target(device, w, h);
        let aspect = w as f32 / h as f32;
        res.renderer.prepare(
            device,
            queue,
            &self.draw,
            self.camera.view_proj(aspect),
            self.camera.eye(),
        );
        if let Some(t) = &res.target {
            t.encode(encoder, &res.renderer);
            res.drawn = Some((self.draw.clone(), self.camera, self.size_px));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        let Some(res) = resources.get::<ViewResources>() else {
            return;
        };
        let Some(bind_group) = &res.bind_group else {
            return;
        };
        pass.set_pipeline(&res.composite);
        pass.set_bind_group(0, bind_group, &[]);
        pass.draw(0..3, 0..1);
    }
}
