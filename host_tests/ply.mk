# PLY reader + meshes: the hosted wrapper sources go into the unit-test
# binary (filter-out: a ports/hosted/build.mk may already list them).
PLY_HOSTED_SRCS := ports/hosted/ply_file.c ports/hosted/mesh_host.c
TEST_SRCS += $(filter-out $(TEST_SRCS),$(PLY_HOSTED_SRCS))
