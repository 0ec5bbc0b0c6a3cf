weft_add_plugin(mesh MeshCollider.cpp TriangleBvh.cpp Plugin.cpp)
