/* Memory of the QEMU MPS2 boards used here (mps2-an386, mps2-an500): code and data in
 * the 4 MiB RAM at address 0 (the vector table first), the stack at its top. */
MEMORY
{
    RAM (rwx) : ORIGIN = 0x00000000, LENGTH = 4M
}

ENTRY(forcestab_reset)

SECTIONS
{
    .text : {
        KEEP(*(.vectors))
        *(.text .text.*)
        *(.rodata .rodata.*)
        KEEP(*(.init)) KEEP(*(.fini))
        . = ALIGN(4);
        __preinit_array_start = .; KEEP(*(.preinit_array)) __preinit_array_end = .;
        __init_array_start = .; KEEP(*(SORT(.init_array.*))) KEEP(*(.init_array)) __init_array_end = .;
        __fini_array_start = .; KEEP(*(SORT(.fini_array.*))) KEEP(*(.fini_array)) __fini_array_end = .;
    } > RAM
    .ARM.exidx : { *(.ARM.exidx* .gnu.linkonce.armexidx.*) } > RAM
    .data : { . = ALIGN(4); *(.data .data.*) } > RAM
    .bss (NOLOAD) : { . = ALIGN(4); __bss_start__ = .; *(.bss .bss.* COMMON) . = ALIGN(4); __bss_end__ = .; } > RAM
    . = ALIGN(8);
    end = .;
    __end__ = .;
    __stack_top = ORIGIN(RAM) + LENGTH(RAM);
    __stack = __stack_top;
}
