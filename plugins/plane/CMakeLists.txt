weft_add_plugin(plane PlaneCollider.cpp Plugin.cpp)
