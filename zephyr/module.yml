# fxr as a Zephyr module -- NOT BUILT HERE (no Zephyr SDK on the machine that
# tests fxr; docs/integration.md).  Add the repository to west.yml or to
# ZEPHYR_EXTRA_MODULES, then CONFIG_FXR=y in prj.conf.
name: fxr
build:
  cmake: zephyr
  kconfig: zephyr/Kconfig
