weft_add_plugin(sphere SphereCollider.cpp Plugin.cpp)
