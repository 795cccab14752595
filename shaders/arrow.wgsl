// Instanced arrows (slip velocity, shear stress, resultants, pivot offset): one unit arrow
// mesh, placed, oriented and scaled per instance in the vertex shader.
//
// Unit-mesh vertex: (cx, cy) a direction around the axis, t in [0, 1] along the part,
// part 0 = shaft side, 1 = head cone side, 2 = head base disc.

struct VsIn {
    @location(0) local: vec4<f32>,
    @location(1) start: vec3<f32>,
    @location(2) vector: vec3<f32>,
    @location(3) color: vec4<f32>,
    @location(4) radius: f32,
};

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) normal: vec3<f32>,
    @location(1) color: vec4<f32>,
    @location(2) world: vec3<f32>,
};

@vertex
fn vs_main(v: VsIn) -> VsOut {
    let len = length(v.vector);
    var dir = vec3<f32>(0.0, 0.0, 1.0);
    if (len > 1e-6) {
        dir = v.vector / len;
    }
    // A basis perpendicular to the arrow.
    var helper = vec3<f32>(0.0, 0.0, 1.0);
    if (abs(dir.z) > 0.9) {
        helper = vec3<f32>(1.0, 0.0, 0.0);
    }
    let u = normalize(cross(dir, helper));
    let w = cross(dir, u);
    let radial = u * v.local.x + w * v.local.y;
    let head_len = min(0.45 * len, 5.0 * v.radius);
    let head_r = 2.4 * v.radius;
    let shaft_len = len - head_len;
    let t = v.local.z;
    let part = i32(round(v.local.w));
    var p = v.start;
    var n = radial;
    if (part == 0) {
        p = v.start + dir * (t * shaft_len) + radial * v.radius;
    } else if (part == 1) {
        p = v.start + dir * (shaft_len + t * head_len) + radial * (head_r * (1.0 - t));
        n = normalize(radial * head_len + dir * head_r);
    } else {
        p = v.start + dir * shaft_len + radial * (head_r * t);
        n = -dir;
    }
    if (len <= 1e-6) {
        p = v.start;
    }
    var o: VsOut;
    o.clip = globals.view_proj * vec4<f32>(p, 1.0);
    o.normal = n;
    o.color = v.color;
    o.world = p;
    return o;
}

@fragment
fn fs_main(i: VsOut) -> @location(0) vec4<f32> {
    return vec4<f32>(shade(i.color.rgb, i.normal, i.world), i.color.a);
}
