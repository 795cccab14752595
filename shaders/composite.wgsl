// Composites the offscreen 3D view (rendered with its own depth buffer and MSAA) into
// egui's render pass: one full-viewport triangle copying the resolved image texel for
// texel (the view's target is the size of the viewport, so nothing is filtered; on a
// software rasteriser a filtered, converted sample per pixel was a large part of a frame).

@group(0) @binding(0) var view_texture: texture_2d<f32>;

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

// The texel under this fragment: uv scaled to the texture's size (a pixel centre maps to
// a texel centre when the two sizes agree; a viewport a pixel off still maps near 1:1).
fn texel(uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(view_texture));
    let at = clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1);
    return textureLoad(view_texture, at, 0);
}

// Bound to the image's sRGB view for an sRGB target (decoded here, encoded by the
// target), and to its raw UNORM view for a linear target such as egui's (the stored
// sRGB bytes copied as they are): either way the window shows what the offscreen image
// holds.
@fragment
fn fs_main(i: VsOut) -> @location(0) vec4<f32> {
    return texel(i.uv);
}

fn to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * 12.92;
    let hi = 1.055 * pow(c, vec3<f32>(1.0 / 2.4)) - 0.055;
    return select(hi, lo, c <= vec3<f32>(0.0031308));
}

// A linear target on a backend that allows no raw view (GLES): the sRGB view, decoded on
// load and encoded again here.
@fragment
fn fs_encode(i: VsOut) -> @location(0) vec4<f32> {
    let c = texel(i.uv);
    return vec4<f32>(to_srgb(c.rgb), c.a);
}
