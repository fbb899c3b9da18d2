#pragma once
// GLSL 3.30 core sources of the renderer's programs (render/renderer.cpp; internal to render/).
// Pinhole and overhead passes: kMeshVertexCommon + kVertexShader with kLitFragment,
// kScreenFragment (the TV) or kFlatFragment (labels). Direct fisheye passes: kMeshVertexCommon +
// kLensVertexShader with kLitFragment or kFlatFragment, and kPlaneVertexShader with
// kPlaneFragment for the TV's plane.

namespace zt::render {

// The first part of both mesh vertex shaders: inputs, room-light uniforms, outputs and the
// lighting. Room light is evaluated per vertex (Gouraud): the meshes have per-face normals on
// their flat faces, so flat faces come out exactly uniform, and llvmpipe's per-fragment pow()
// would cost more than the rest of the frame.
constexpr const char* kMeshVertexCommon = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_nrm;
uniform mat4 u_model;
uniform vec4 u_rgba;
uniform vec3 u_to_light;
uniform float u_ambient;
uniform float u_directional;
uniform float u_inv_gamma;
out vec4 v_colour;
out vec2 v_arena;
void lightVertex() {
  v_arena = (u_model * vec4(a_pos, 1.0)).xy;
  float lambert = max(dot(normalize(mat3(u_model) * a_nrm), u_to_light), 0.0);
  vec3 lin = clamp(u_rgba.rgb * (u_ambient + u_directional * lambert), 0.0, 1.0);
  v_colour = vec4(pow(lin, vec3(u_inv_gamma)), u_rgba.a);
}
)";

// After kMeshVertexCommon: the pinhole and overhead passes' projection.
constexpr const char* kVertexShader = R"(
uniform mat4 u_mvp;
void main() {
  lightVertex();
  gl_Position = u_mvp * vec4(a_pos, 1.0);
}
)";

// After kMeshVertexCommon: each vertex projected through an equidistant fisheye (r = f theta)
// straight into the lens image (render/lod.hpp bounds the error of the straight edges drawn
// between them). Depth is the distance from the lens, linear between near and far; clip plane 0
// drops what lies beyond u_cos_clip off axis (where the projection wraps round behind the
// camera), plane 1 what is nearer than near.
constexpr const char* kLensVertexShader = R"(
uniform mat4 u_model_view;
uniform vec4 u_lens;
uniform vec4 u_viewport;
uniform float u_cos_clip;
out float gl_ClipDistance[2];
void main() {
  lightVertex();
  vec3 c = (u_model_view * vec4(a_pos, 1.0)).xyz;
  float d = length(c);
  float rho = length(c.xy);
  vec2 dir = rho > 0.0 ? c.xy / rho : vec2(0.0);
  vec2 px = u_lens.zw + u_lens.xy * atan(rho, c.z) * dir;
  gl_Position = vec4(2.0 * px.x / u_viewport.x - 1.0, 1.0 - 2.0 * px.y / u_viewport.y,
                     2.0 * (d - u_viewport.z) / (u_viewport.w - u_viewport.z) - 1.0, 1.0);
  gl_ClipDistance[0] = c.z / max(d, 1e-9) - u_cos_clip;
  gl_ClipDistance[1] = d - u_viewport.z;
}
)";

// The TV's plane z = 0 in the direct fisheye path, drawn as a grid over the whole image (8 px
// cells) whose vertices carry the exact lens ray there. Each vertex is put where its ray meets the
// plane, with w = the distance along the ray: the GPU's perspective-correct interpolation then
// gives each fragment the arena point of its own ray up to how far the ray field bends within a
// cell (~3e-4 rad for 0.05 rad cells, far below a pixel's footprint on the ground at any
// distance). Clip distances cut the grid to the panel's outline (rays that miss the plane, above
// the horizon, are put 4 m out, beyond it). Inside the screen rectangle it shows the field as
// kScreenFragment does, on the bezel the panel's lit colour. Everything else in the scene lies
// above the plane, so along any ray the plane is the farthest surface: the grid sits at the far
// depth (1.0, the clear value) and fills only the pixels nothing else covered, the early depth
// test skipping the covered ones.
constexpr const char* kPlaneVertexShader = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_ray;
uniform mat3 u_cam_rot;
uniform vec3 u_cam_pos;
uniform vec4 u_viewport;
uniform vec4 u_panel_rect;
out vec2 v_arena;
out float gl_ClipDistance[4];
void main() {
  vec3 dir = u_cam_rot * a_ray;
  float t = dir.z < 0.0 ? min(-u_cam_pos.z / dir.z, u_viewport.w) : u_viewport.w;
  vec2 p = u_cam_pos.xy + t * dir.xy;
  v_arena = p;
  gl_Position = vec4(a_pos.xy * t, t, t);
  gl_ClipDistance[0] = p.x - u_panel_rect.x;
  gl_ClipDistance[1] = u_panel_rect.z - p.x;
  gl_ClipDistance[2] = p.y - u_panel_rect.y;
  gl_ClipDistance[3] = u_panel_rect.w - p.y;
}
)";

constexpr const char* kPlaneFragment = R"(#version 330 core
in vec2 v_arena;
uniform vec4 u_screen_rect;
uniform vec4 u_panel_rgba;
uniform sampler2D u_field;
uniform vec4 u_uv_map;
uniform float u_black;
uniform int u_label_mode;
uniform vec4 u_label;
out vec4 o_colour;
void main() {
  vec2 uv = vec2(u_uv_map.x * v_arena.x + u_uv_map.y, u_uv_map.z * v_arena.y + u_uv_map.w);
  vec3 field = texture(u_field, uv).rgb;
  bool on_screen = all(greaterThanEqual(v_arena, u_screen_rect.xy)) &&
                   all(lessThanEqual(v_arena, u_screen_rect.zw));
  if (u_label_mode != 0)
    o_colour = u_label;
  else
    o_colour = on_screen ? vec4(vec3(u_black) + (1.0 - u_black) * field, 1.0) : u_panel_rgba;
}
)";

// Lit by the room: the vertex colour.
constexpr const char* kLitFragment = R"(#version 330 core
in vec4 v_colour;
out vec4 o_colour;
void main() { o_colour = v_colour; }
)";

// The emissive TV screen: field texel c shown as black + (1 - black) c.
constexpr const char* kScreenFragment = R"(#version 330 core
in vec2 v_arena;
uniform sampler2D u_field;
uniform vec4 u_uv_map;
uniform float u_black;
out vec4 o_colour;
void main() {
  vec2 uv = vec2(u_uv_map.x * v_arena.x + u_uv_map.y, u_uv_map.z * v_arena.y + u_uv_map.w);
  o_colour = vec4(vec3(u_black) + (1.0 - u_black) * texture(u_field, uv).rgb, 1.0);
}
)";

// Label ids: a flat colour holding the id's three low bytes (exact through an RGBA8 target).
constexpr const char* kFlatFragment = R"(#version 330 core
uniform vec4 u_label;
out vec4 o_colour;
void main() { o_colour = u_label; }
)";

}  // namespace zt::render
