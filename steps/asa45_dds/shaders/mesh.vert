// mesh.vert - asa04 (section 1.4): each vertex from the model's space to the screen.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUV;  // asa13 (section 1.7): the texture coordinate
layout(location = 6) in vec3 aColor;  // asa32 (section 3.2): the vertex colour (2 to 5: kept for asa36's instance matrix)
layout(location = 7) in vec3 aNormal;  // asa33 (section 3.3): the vertex normal
uniform mat4 uWorld;     // the model's space to the world's
uniform mat3 uNormalMatrix;  // asa33: moves normals as uWorld moves the surface
uniform mat4 uViewProj;  // the camera: the world's space to the screen's
uniform mat3 uUvTransform;  // asa32: the map's placement (offset, tiling, angle)
out vec3 vWorld;         // the position in the world, for the fragment's shading
out vec2 vUV;
out vec3 vColor;
out vec3 vNormal;
void main() {
    vec4 world = uWorld * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vUV = (uUvTransform * vec3(aUV, 1.0)).xy;
    vColor = aColor;
    vNormal = uNormalMatrix * aNormal;
    gl_Position = uViewProj * world;
}
