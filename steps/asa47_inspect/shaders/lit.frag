// lit.frag - asa35 (section 3.5): per-pixel Blinn-Phong. Each light adds diffuse * (n . l)
// and, for the half vector h between the light and the eye, specular * (n . h)^shininess.
in vec3 vWorld;
in vec2 vUV;
in vec3 vColor;
in vec3 vNormal;
uniform vec3 uEye;
uniform vec3 uColor;
uniform bool uTextured;
uniform bool uVertexColors;
uniform float uOpacity;
uniform sampler2D uTexture;
uniform vec3 uAmbient;
uniform vec3 uSpecular;
uniform float uShininess;
uniform vec3 uAmbientLight;
const int kMaxLights = 8;
uniform int uLightCount;
uniform int uLightKind[kMaxLights];  // 0 omni, 1 spot, 2 directional, 3 at the eye
uniform vec3 uLightColor[kMaxLights];
uniform vec3 uLightPosition[kMaxLights];
uniform vec3 uLightDirection[kMaxLights];
uniform vec2 uLightCone[kMaxLights];  // cosines of the hotspot and the falloff
// asa44: self-illumination (a map's brightness where it has one) and the opacity map's brightness.
uniform float uSelfIllum;
uniform bool uSelfIllumMapped, uOpacityMapped;
uniform sampler2D uSelfIllumMap, uOpacityMap;
float Mono(vec4 c) { return (c.r + c.g + c.b) / 3.0 * c.a; }  // Max's "RGB intensity"
out vec4 fragColor;
void main() {
    vec3 toEye = normalize(uEye - vWorld);
    vec3 n = normalize(vNormal);
    if (!gl_FrontFacing) n = -n;  // a face seen from behind (two-sided parts)
    vec3 base = uVertexColors ? vColor : uTextured ? texture(uTexture, vUV).rgb : uColor;
    vec3 ambient = uTextured || uVertexColors ? base : uAmbient;
    vec3 color = ambient * uAmbientLight, shine = vec3(0.0);
    for (int i = 0; i < uLightCount; ++i) {
        vec3 toLight;
        float amount = 1.0;
        if (uLightKind[i] == 2) {
            toLight = -uLightDirection[i];
        } else {
            vec3 position = uLightKind[i] == 3 ? uEye : uLightPosition[i];
            toLight = normalize(position - vWorld);
            if (uLightKind[i] == 1)
                amount = smoothstep(uLightCone[i].y, uLightCone[i].x, dot(-toLight, uLightDirection[i]));
        }
        float diffuse = max(dot(n, toLight), 0.0);
        if (diffuse <= 0.0) continue;
        vec3 h = normalize(toLight + toEye);
        float highlight = pow(max(dot(n, h), 0.0), uShininess);
        color += amount * uLightColor[i] * base * diffuse;
        shine += amount * uLightColor[i] * uSpecular * highlight;
    }
    // asa44: self-illuminated, the surface shows its own colour where the lights would shade it.
    float self = uSelfIllumMapped ? Mono(texture(uSelfIllumMap, vUV)) : uSelfIllum;
    float opacity = uOpacity * (uOpacityMapped ? Mono(texture(uOpacityMap, vUV)) : 1.0);
    fragColor = vec4(mix(color, base, self) + shine, opacity);
}
