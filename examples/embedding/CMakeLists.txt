# A program that uses cdpm as a library, through include/cdpm/cdpm.h only;
# built with the rest and run by tests/examples/test_embedding.py.
add_executable(embedding_example main.cpp)
target_link_libraries(embedding_example PRIVATE cdpm::cdpm)
