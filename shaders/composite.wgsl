// Composites the offscreen 3D view (rendered with its own depth buffer and MSAA) into
// egui's render pass: one full-viewport triangle sampling the resolved image.

@group(0) @binding(0) var view_texture: texture_2d<f32>;
@group(0) @binding(1) var view_sampler: sampler;

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) i: u32) -> VsOut {
    // (0,0) (2,0) (0,2) in uv cover the viewport with one triangle.
    let uv = vec2<f32>(f32((i << 1u) & 2u), f32(i & 2u));
    var o: VsOut;
    o.clip = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    o.uv = uv;
    return o;
}

fn to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

// For an sRGB target: the hardware encodes.
@fragment
fn fs_srgb_target(i: VsOut) -> @location(0) vec4<f32> {
    return textureSample(view_texture, view_sampler, i.uv);
}

// For a linear (UNORM) target, as egui uses: encode here so the image looks as offscreen.
@fragment
fn fs_unorm_target(i: VsOut) -> @location(0) vec4<f32> {
    let c = textureSample(view_texture, view_sampler, i.uv);
    return vec4<f32>(to_srgb(c.rgb), c.a);
}
