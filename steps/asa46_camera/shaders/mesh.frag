// mesh.frag - asa04 (section 1.4): flat shading without normals. The face normal is the
// cross product of the position's screen-space derivatives, turned to face the eye, so
// the shape reads as soon as the positions are right.
in vec3 vWorld;
in vec2 vUV;
in vec3 vColor;
uniform vec3 uEye;
uniform vec3 uColor;
uniform bool uTextured;      // asa13 (section 1.7): the texture replaces the colour
uniform sampler2D uTexture;  // bound to texture unit 0
uniform bool uVertexColors;  // asa32 (section 3.2): the vertex colours replace both
uniform float uOpacity;      // asa32: 1 - the material's transparency
uniform float uSelfIllum;    // asa44: as in lit.frag
uniform bool uSelfIllumMapped, uOpacityMapped;
uniform sampler2D uSelfIllumMap, uOpacityMap;
float Mono(vec4 c) { return (c.r + c.g + c.b) / 3.0 * c.a; }
out vec4 fragColor;
void main() {
    vec3 toEye = normalize(uEye - vWorld);
    vec3 n = cross(dFdx(vWorld), dFdy(vWorld));
    n = dot(n, n) > 1e-20 ? normalize(n) : toEye;
    if (dot(n, toEye) < 0.0) n = -n;
    const vec3 toLight = normalize(vec3(0.35, 0.8, -0.55));  // from above, front right
    float light = 0.22 + 0.55 * max(dot(n, toLight), 0.0) + 0.23 * max(dot(n, toEye), 0.0);
    vec3 base = uVertexColors ? vColor : uTextured ? texture(uTexture, vUV).rgb : uColor;
    float self = uSelfIllumMapped ? Mono(texture(uSelfIllumMap, vUV)) : uSelfIllum;
    float opacity = uOpacity * (uOpacityMapped ? Mono(texture(uOpacityMap, vUV)) : 1.0);
    fragColor = vec4(base * mix(light, 1.0, self), opacity);
}
