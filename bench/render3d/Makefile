# Build the 3D renderer benchmark against a gfxlab build tree's runtime.
#   cmake -S . -B build && make -C build gfx_runtime      (from the repository root)
#   apt-get install -y libosmesa6-dev
#   make -C bench/render3d BUILD=$PWD/build
#   LP_NUM_THREADS=1 GALLIUM_DRIVER=llvmpipe build/bench_render3d 15
BUILD ?= ../../build
ROOT := $(dir $(abspath $(lastword $(MAKEFILE_LIST))))../..
CFLAGS ?= -std=c17 -O2 -ffp-contract=off -D_POSIX_C_SOURCE=200809L -Wall -Wextra

$(BUILD)/bench_render3d: bench_render3d.c $(BUILD)/libgfx_runtime.a
	$(CC) $(CFLAGS) -I$(ROOT)/runtime -o $@ bench_render3d.c $(BUILD)/libgfx_runtime.a \
	    -lOSMesa -lpng -ldeflate -lz -lgif -ljpeg -lfreetype -lbrotlidec -lm

.PHONY: run
run: $(BUILD)/bench_render3d
	LP_NUM_THREADS=1 GALLIUM_DRIVER=llvmpipe $(BUILD)/bench_render3d 15
