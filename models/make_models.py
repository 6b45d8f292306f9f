import math
V=[(0,0,60),(-40,-40,0),(40,-40,0),(40,40,0),(-40,40,0),(0,0,0)]
F=[(1,2,0),(2,3,0),(3,4,0),(4,1,0),(5,2,1),(5,3,2),(5,4,3),(5,1,4)]
def sub(a,b): return [a[i]-b[i] for i in range(3)]
def cross(a,b): return [a[1]*b[2]-a[2]*b[1],a[2]*b[0]-a[0]*b[2],a[0]*b[1]-a[1]*b[0]]
def norm(a):
    l=math.sqrt(sum(x*x for x in a)); return [x/l for x in a]
f=lambda x: "%.4f"%x
o=[]
w=o.append
w("*3DSMAX_ASCIIEXPORT\t200")
w('*COMMENT "AsciiExport Version  2.00 - Sun Dec 13 12:00:00 2026"')
w("*SCENE {")
for l in ['*SCENE_FILENAME "asa00_pyramid.max"','*SCENE_FIRSTFRAME 0','*SCENE_LASTFRAME 100','*SCENE_FRAMESPEED 30','*SCENE_TICKSPERFRAME 160','*SCENE_BACKGROUND_STATIC 0.0000\t0.0000\t0.0000','*SCENE_AMBIENT_STATIC 0.0000\t0.0000\t0.0000']: w("\t"+l)
w("}")
w("*MATERIAL_LIST {")
w("\t*MATERIAL_COUNT 1")
w("\t*MATERIAL 0 {")
for l in ['*MATERIAL_NAME "Pyramid"','*MATERIAL_CLASS "Standard"','*MATERIAL_AMBIENT 0.5882\t0.4706\t0.2353','*MATERIAL_DIFFUSE 0.8941\t0.7216\t0.3608','*MATERIAL_SPECULAR 0.9000\t0.9000\t0.9000','*MATERIAL_SHINE 0.1000','*MATERIAL_SHINESTRENGTH 0.0000','*MATERIAL_TRANSPARENCY 0.0000','*MATERIAL_WIRESIZE 1.0000','*MATERIAL_SHADING Blinn','*MATERIAL_XP_FALLOFF 0.0000','*MATERIAL_SELFILLUM 0.0000','*MATERIAL_FALLOFF In','*MATERIAL_XP_TYPE Filter']: w("\t\t"+l)
w("\t}")
w("}")
w("*GEOMOBJECT {")
w('\t*NODE_NAME "Pyramid01"')
w("\t*NODE_TM {")
for l in ['*NODE_NAME "Pyramid01"','*INHERIT_POS 0 0 0','*INHERIT_ROT 0 0 0','*INHERIT_SCL 0 0 0','*TM_ROW0 1.0000\t0.0000\t0.0000','*TM_ROW1 0.0000\t1.0000\t0.0000','*TM_ROW2 0.0000\t0.0000\t1.0000','*TM_ROW3 0.0000\t0.0000\t0.0000','*TM_POS 0.0000\t0.0000\t0.0000','*TM_ROTAXIS 0.0000\t0.0000\t0.0000','*TM_ROTANGLE 0.0000','*TM_SCALE 1.0000\t1.0000\t1.0000','*TM_SCALEAXIS 0.0000\t0.0000\t0.0000','*TM_SCALEAXISANG 0.0000']: w("\t\t"+l)
w("\t}")
w("\t*MESH {")
w("\t\t*TIMEVALUE 0")
w("\t\t*MESH_NUMVERTEX %d"%len(V))
w("\t\t*MESH_NUMFACES %d"%len(F))
w("\t\t*MESH_VERTEX_LIST {")
for i,v in enumerate(V): w("\t\t\t*MESH_VERTEX %4d\t%s"%(i,"\t".join(f(x) for x in v)))
w("\t\t}")
w("\t\t*MESH_FACE_LIST {")
for i,(a,b,c) in enumerate(F):
    sg = 2+i if i<4 else 1
    w("\t\t\t*MESH_FACE %4d:    A: %4d B: %4d C: %4d AB:    1 BC:    1 CA:    1\t *MESH_SMOOTHING %d \t*MESH_MTLID 0"%(i,a,b,c,sg))
w("\t\t}")
w("\t\t*MESH_NUMCVERTEX 0")
w("\t\t*MESH_NORMALS {")
for i,(a,b,c) in enumerate(F):
    n=norm(cross(sub(V[b],V[a]),sub(V[c],V[a])))
    w("\t\t\t*MESH_FACENORMAL %d\t%s"%(i,"\t".join(f(x) for x in n)))
    for k in (a,b,c): w("\t\t\t\t*MESH_VERTEXNORMAL %d\t%s"%(k,"\t".join(f(x) for x in n)))
w("\t\t}")
w("\t}")
for l in ['*PROP_MOTIONBLUR 0','*PROP_CASTSHADOW 1','*PROP_RECVSHADOW 1','*MATERIAL_REF 0']: w("\t"+l)
w("}")
open("asa00_pyramid.ASE","w").write("\n".join(o)+"\n")
