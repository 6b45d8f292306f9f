// instanced.vert - asa36 (section 3.6): mesh.vert with the world matrix per instance.
// Attributes 2 to 5 are the four columns of the instance's matrix: they advance once
// per instance (glVertexAttribDivisor), not once per vertex.
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec2 aUV;
layout(location = 2) in mat4 aWorld;
layout(location = 6) in vec3 aColor;
layout(location = 7) in vec3 aNormal;
uniform mat4 uViewProj;
uniform mat3 uUvTransform;
out vec3 vWorld;
out vec2 vUV;
out vec3 vColor;
out vec3 vNormal;
void main() {
    vec4 world = aWorld * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vUV = (uUvTransform * vec3(aUV, 1.0)).xy;
    vColor = aColor;
    vNormal = transpose(inverse(mat3(aWorld))) * aNormal;  // asa33: the normal matrix, per instance
    gl_Position = uViewProj * world;
}
