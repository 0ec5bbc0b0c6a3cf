weft_add_plugin(mesh MeshCollider.cpp MeshFeatures.cpp OverlappingParts.cpp PseudoNormals.cpp
  TriangleBvh.cpp WindingNumber.cpp Plugin.cpp)
