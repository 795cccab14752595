// Unlit lines: the ground grid, the scale, the trajectory trail.

struct VsIn {
    @location(0) position: vec3<f32>,
    @location(1) color: vec4<f32>,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var o: VsOut;
    o.clip = globals.view_proj * vec4<f32>(v.position, 1.0);
    // Pull lines a hair towards the camera so they win against the surface they lie on.
    o.clip.z = o.clip.z - 2e-5 * o.clip.w;
    o.color = v.color;
    return o;
}

@fragment
fn fs_main(i: VsOut) -> @location(0) vec4<f32> {
    return i.color;
}
