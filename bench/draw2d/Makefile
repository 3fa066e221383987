# bench/draw2d: d2 against cairo. Needs libcairo2-dev (apt-get install -y libcairo2-dev).
# Builds only the runtime files the benchmark uses, at the project's -O2.
RT := ../../runtime
CFLAGS ?= -O2
override CFLAGS += -std=c17 -ffp-contract=off -D_POSIX_C_SOURCE=200809L -I$(RT) $(shell pkg-config --cflags cairo)
SRC := bench_draw2d.c $(RT)/core/rs.c $(RT)/core/image.c $(RT)/core/canvas.c $(RT)/raster2d/d2_line.c $(RT)/raster2d/d2_poly.c \
       $(RT)/raster2d/d2_curve.c $(RT)/raster2d/d2_clip.c $(RT)/raster2d/d2_seed.c
LIBS := $(shell pkg-config --libs cairo) -lm

bench_draw2d: $(SRC) $(RT)/raster2d/d2.h $(RT)/raster2d/d2_span.h ../median.h
	$(CC) $(CFLAGS) -o $@ $(SRC) $(LIBS)

run: bench_draw2d
	./bench_draw2d

clean:
	rm -f bench_draw2d

.PHONY: run clean
