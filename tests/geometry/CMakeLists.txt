hybrid_add_tests(geometry segment_distance.cpp two_link_ik.cpp support_polygon.cpp)
