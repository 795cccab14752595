// Shared by every pipeline: camera and light. Prepended to each shader at build time.
struct Globals {
    view_proj: mat4x4<f32>,
    // xyz: camera position (world, m); w unused.
    eye: vec4<f32>,
    // xyz: direction the light travels (world, unit); w: ambient level.
    light: vec4<f32>,
};

@group(0) @binding(0) var<uniform> globals: Globals;

// Lambert diffuse with a hemisphere ambient (sky above, ground bounce below) and a small
// specular highlight, in linear colour.
fn shade(albedo: vec3<f32>, normal: vec3<f32>, world: vec3<f32>) -> vec3<f32> {
    let n = normalize(normal);
    let l = -globals.light.xyz;
    let diffuse = max(dot(n, l), 0.0);
    let hemi = mix(0.35, 1.0, 0.5 + 0.5 * n.z);
    let v = normalize(globals.eye.xyz - world);
    let h = normalize(l + v);
    let spec = pow(max(dot(n, h), 0.0), 32.0) * 0.15;
    return albedo * (globals.light.w * hemi + 0.75 * diffuse) + vec3<f32>(spec);
}
