# The example controller through the Makefile route: the library from the generated
# Makefile (one folder per configuration), linked into a host program or a Cortex-M image
# for the QEMU MPS2 boards (examples/cortex-m: start-up code, linker script, semihosting).
#
#   make -C examples/controller REAL=float                 # build/host-float/controller
#   make -C examples/controller CPU=m4f REAL=float         # build/m4f-float/controller.elf
#   make -C examples/controller CPU=m7                     # build/m7-double/controller.elf
GENERATED ?= ../../generated/c
BOARD ?= ../cortex-m
REAL ?= double
CPU ?=
OUT ?= build/$(if $(CPU),$(CPU),host)-$(REAL)
ifeq ($(origin CC),default)
CC = $(if $(CPU),arm-none-eabi-gcc,cc)
endif
ifeq ($(origin AR),default)
AR = $(if $(CPU),arm-none-eabi-ar,ar)
endif
CFLAGS ?= -O2
LIBRARY = $(OUT)/forcestab/libforcestab.a
CPU_FLAGS = $(shell $(MAKE) -s --no-print-directory -C $(GENERATED) CPU=$(CPU) cpu-flags)
ifeq ($(CPU),)
PROGRAM = $(OUT)/controller
BOARD_SOURCES =
BOARD_LDFLAGS =
else
PROGRAM = $(OUT)/controller.elf
BOARD_SOURCES = $(BOARD)/startup.c
BOARD_LDFLAGS = --specs=nano.specs --specs=rdimon.specs -u _printf_float -T $(BOARD)/mps2.ld
endif

$(PROGRAM): controller.c $(BOARD_SOURCES) $(LIBRARY)
	$(CC) -std=c99 $(CPU_FLAGS) $(CFLAGS) -DFORCESTAB_REAL=$(REAL) -I$(GENERATED) controller.c $(BOARD_SOURCES) \
		$(BOARD_LDFLAGS) $(LIBRARY) -lm -o $@

$(LIBRARY): FORCE
	$(MAKE) -C $(GENERATED) CC=$(CC) AR=$(AR) CPU=$(CPU) REAL=$(REAL) CFLAGS="$(CFLAGS)" OUT=$(abspath $(OUT))/forcestab

clean:
	rm -rf build

FORCE:
.PHONY: clean FORCE
