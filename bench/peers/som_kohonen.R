# Helper of bench/peers/som_kohonen.py (which documents the mapping onto our SOM):
#   Rscript som_kohonen.R POINTS.f64 INIT.f64 EPOCHS ALPHA1 ALPHA2 RADIUS1 RADIUS2 SEEDS REPS OUT
# POINTS, INIT: float64 little-endian N×2 row-major. kohonen::som, online mode, on a closed
# chain somgrid(nrow(INIT), 1, "rectangular", "gaussian", toroidal = TRUE), started at INIT.
# Writes OUT/codes-<seed>.f64 (N×2 row-major) for seeds 1..SEEDS and OUT/seconds.txt: the
# wall time of som() alone for REPS runs (seeds 1001.., after one warm-up), one a line,
# OUT/unit_distances_seconds.txt: the same for unit.distances(grid), which som() computes
# first (most of its time on a toroidal chain), and OUT/version.txt.
args <- commandArgs(trailingOnly = TRUE)
if (length(args) != 10) stop("usage: som_kohonen.R POINTS INIT EPOCHS A1 A2 R1 R2 SEEDS REPS OUT")
suppressPackageStartupMessages(library(kohonen))

read_xy <- function(path) {
  v <- readBin(path, "double", n = file.size(path) / 8, size = 8, endian = "little")
  matrix(v, ncol = 2, byrow = TRUE)
}
points <- read_xy(args[1])
init <- read_xy(args[2])
epochs <- as.integer(args[3])
alpha <- as.numeric(args[4:5])
radius <- as.numeric(args[6:7])
seeds <- as.integer(args[8])
reps <- as.integer(args[9])
out <- args[10]
grid <- somgrid(nrow(init), 1, "rectangular", neighbourhood.fct = "gaussian", toroidal = TRUE)

fit <- function(seed) {
  set.seed(seed)  # the presentation order: kohonen draws each input uniformly (with replacement)
  start <- Sys.time()
  m <- som(points, grid = grid, rlen = epochs, alpha = alpha, radius = radius, init = init,
           mode = "online", keep.data = FALSE)
  list(codes = m$codes[[1]], seconds = as.numeric(difftime(Sys.time(), start, units = "secs")))
}

writeLines(sprintf("%s (%s)", as.character(packageVersion("kohonen")), R.version.string), file.path(out, "version.txt"))
invisible(fit(1000))  # warm-up
seconds <- vapply(seq_len(reps), function(i) fit(1000 + i)$seconds, numeric(1))
writeLines(format(seconds, digits = 17), file.path(out, "seconds.txt"))
ud <- vapply(seq_len(reps), function(i) {
  start <- Sys.time()
  unit.distances(grid)
  as.numeric(difftime(Sys.time(), start, units = "secs"))
}, numeric(1))
writeLines(format(ud, digits = 17), file.path(out, "unit_distances_seconds.txt"))
for (s in seq_len(seeds)) {
  codes <- fit(s)$codes
  writeBin(as.vector(t(codes)), file.path(out, sprintf("codes-%d.f64", s)), size = 8, endian = "little")
}
