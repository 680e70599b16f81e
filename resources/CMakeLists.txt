# Bundled resources compiled into the binary: the default projects (so `strata` opens one wherever it
# is installed) and the OCIO config (:/ocio/config.ocio).
qt_add_library(strata_resources STATIC)
qt_add_resources(strata_resources "projects"
  PREFIX "/"
  FILES
    projects/cascades.strata.json
    projects/sphere.strata.json
    projects/torus.strata.json
    projects/terrain.strata.json
    ocio/config.ocio
)
