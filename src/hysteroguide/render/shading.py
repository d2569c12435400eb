"""The look of the endoscope image: mucosa colours, the lamp at the tip, and the camera's shaders.

Lighting model: the light guide ends at the tip beside the lens, so the lamp sits at the eye. Irradiance falls
off as 1/d² (the inverse-square law of a point source) and the diffuse term is Lambert's cos θ with θ between the
surface normal and the line of sight, so the wall beside the tip is bright and the lumen ahead, far away, is dark.
A small wet-mucosa specular lobe, a hue-preserving clamp (a lit wall saturates to pink, not to white) and the
display gamma follow. Mucosa within a millimetre of the lens is out of focus and glows red with the light
scattered inside it (the "red-out" of a lens against the wall). Normals come from screen-space derivatives of the
view-space position (``dFdx``/``dFdy``), so only positions are uploaded per frame; the mucosa's mottling is a
fixed per-vertex tint (uploaded once; per-pixel noise cost a sixth of a frame on llvmpipe).

Back faces are culled (on the CPU before the draw, and by GL); a lens inside the tissue volume (pushed into the
wall, found by a ray-parity test on the CPU) gets a frame of the red-out colour at depth 0 instead of a draw.

Outputs of the one pass: colour attachment 0 (RGBA8, gamma-encoded colour) and attachment 1 (RG32F: metric
depth along the view axis in metres, and face index + 1 when face ids are asked for, else 1; 0 where nothing was
hit). ``gl_PrimitiveID`` costs about a third of a frame on llvmpipe, so the face-id variant is compiled only when
asked for.
"""

from __future__ import annotations

import numpy as np

# Colours are linear RGB reflectances. The endocervical (columnar) epithelium looks red, the ectocervical
# (squamous) epithelium pink (Sellors & Sankaranarayanan, "Colposcopy and treatment of cervical intraepithelial
# neoplasia: a beginners' manual", IARC 2003, ch. 1) [S for the hues; the numbers are E]
ALBEDO_LUMEN = (0.80, 0.24, 0.22)  # canal and cavity (visual_is_inner faces) [E]
ALBEDO_OUTER = (0.85, 0.40, 0.38)  # ectocervix and the rest of the outer surface [E]
COLOUR_RED_OUT = (0.40, 0.03, 0.03)  # mucosa touching the lens: out of focus, lit from within [E]
RED_OUT_FROM_M = 1.0e-3  # the red-out starts 1 mm from the lens ... [E]
RED_OUT_FULL_M = 0.2e-3  # ... and is complete at 0.2 mm [E]
LAMP_REFERENCE_M = 3e-3  # the lamp gives full scale on a wall 3 mm ahead (canal diameters 3-10 mm, clinical-
# parameters.md §1) [E]
SPECULAR = 0.25  # wet mucosa under saline: a weak highlight where the wall faces the lens [E]
SHININESS = 30.0  # [E]
GAMMA = 2.2  # display encoding, the sRGB/Rec. 709 approximation (IEC 61966-2-1) [S]
TINT_AMPLITUDE = 0.12  # mottling of the mucosa: ±12 % albedo per vertex (patches of the mesh's ~1 mm size) [E]

VERTEX_SHADER = """
#version 330
uniform mat4 u_view;
uniform mat4 u_proj;
in vec3 in_pos;
in vec2 in_surface;  // albedo tint, share of lumen faces at the vertex
out vec3 v_view;
out vec2 v_surface;
void main() {
    vec4 p = u_view * vec4(in_pos, 1.0);
    v_view = p.xyz;
    v_surface = in_surface;
    gl_Position = u_proj * p;
}
"""

_FRAGMENT_SHADER = """
#version 330
uniform vec3 u_albedo_lumen;
uniform vec3 u_albedo_outer;
uniform vec3 u_red_out;
uniform vec2 u_red_out_range;
uniform float u_lamp_ref;
uniform float u_specular;
uniform float u_shininess;
uniform float u_gamma;
in vec3 v_view;
in vec2 v_surface;
layout(location = 0) out vec4 f_colour;
layout(location = 1) out vec2 f_depth_id;

void main() {
    vec3 n = normalize(cross(dFdx(v_view), dFdy(v_view)));
    float d = length(v_view);
    float c = abs(dot(n, v_view / d));
    float fall = (u_lamp_ref / d) * (u_lamp_ref / d);
    float tex = v_surface.x;
    vec3 albedo = mix(u_albedo_outer, u_albedo_lumen, v_surface.y);
    vec3 lin = albedo * tex * c * fall + vec3(u_specular * pow(c, u_shininess) * fall);
    float m = max(lin.r, max(lin.g, lin.b));
    if (m > 1.0) lin /= m;
    lin = mix(lin, u_red_out * tex, 1.0 - smoothstep(u_red_out_range.y, u_red_out_range.x, d));
    f_colour = vec4(pow(lin, vec3(1.0 / u_gamma)), 1.0);
    f_depth_id = vec2(-v_view.z, FACE_ID);
}
"""


def mucosa_tint(n_vertices: int) -> np.ndarray:
    """The fixed per-vertex albedo factor, 1 ± TINT_AMPLITUDE (the same for every camera: a seeded generator)."""
    return 1.0 + TINT_AMPLITUDE * np.random.default_rng(0).uniform(-1.0, 1.0, n_vertices)


def fragment_shader(face_ids: bool) -> str:
    """The fragment shader; with ``face_ids`` it writes ``gl_PrimitiveID + 1`` beside the depth."""
    return _FRAGMENT_SHADER.replace("FACE_ID", "float(gl_PrimitiveID + 1)" if face_ids else "1.0")


def shading_uniforms() -> dict[str, float | tuple[float, ...]]:
    """The fragment shader's constant uniforms."""
    return {"u_albedo_lumen": ALBEDO_LUMEN, "u_albedo_outer": ALBEDO_OUTER, "u_red_out": COLOUR_RED_OUT,
            "u_red_out_range": (RED_OUT_FROM_M, RED_OUT_FULL_M), "u_lamp_ref": LAMP_REFERENCE_M,
            "u_specular": SPECULAR, "u_shininess": SHININESS, "u_gamma": GAMMA}
