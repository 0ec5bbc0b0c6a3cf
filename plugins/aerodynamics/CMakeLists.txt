weft_add_plugin(aerodynamics Aerodynamics.cpp CurlNoise.cpp TriangleAirForce.cpp WindArrows.cpp
                WindField.cpp Plugin.cpp)
