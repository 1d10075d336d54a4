# Timing constraints of the stereovp DE2-70 top (TimeQuest). Not run through Quartus here
# (docs/board.md): check the generated-clock targets against the ALTPLLs that replace
# rtl/board/board_pll.v, and the SSRAM figures against the data sheet of the fitted part.

# Board oscillators
create_clock -name iCLK_50 -period 20.000 [get_ports {iCLK_50}]
create_clock -name iCLK_28 -period 34.921 [get_ports {iCLK_28}]   ;# 28.63636 MHz = 315/11 MHz

# The cameras' pixel clocks, returned by each D5M on its header's clock input (96 MHz: the
# sensor PLL at M=96, N=5, P1=5 from the 25 MHz XCLKIN, docs/platform.md)
create_clock -name pixclk_left  -period 10.417 [get_ports {GPIO_CLKIN_N1}]
create_clock -name pixclk_right -period 10.417 [get_ports {GPIO_CLKIN_N0}]

# PLL outputs (board_pll.v; an ALTPLL per input clock, outputs in this order)
create_generated_clock -name clk_mem  -source [get_ports {iCLK_50}] -multiply_by 1 -divide_by 1 \
  [get_pins {u_pll|u_pll50|altpll_component|pll|clk[0]}]
create_generated_clock -name clk_pu   -source [get_ports {iCLK_50}] -multiply_by 1 -divide_by 5 \
  [get_pins {u_pll|u_pll50|altpll_component|pll|clk[1]}]
create_generated_clock -name clk_xclk -source [get_ports {iCLK_50}] -multiply_by 1 -divide_by 2 \
  [get_pins {u_pll|u_pll50|altpll_component|pll|clk[2]}]
create_generated_clock -name clk_vga  -source [get_ports {iCLK_28}] -multiply_by 80 -divide_by 91 \
  [get_pins {u_pll|u_pll28|altpll_component|pll|clk[0]}]

# Clocks forwarded to the board: SSRAM clock, sensor XCLKIN, VGA DAC clock (inverted, so the DAC
# samples in the middle of the pixel)
create_generated_clock -name sram_clk -source [get_pins {u_pll|u_pll50|altpll_component|pll|clk[0]}] \
  [get_ports {oSRAM_CLK}]
create_generated_clock -name xclk_left  -source [get_pins {u_pll|u_pll50|altpll_component|pll|clk[2]}] \
  [get_ports {GPIO_CLKOUT_N1}]
create_generated_clock -name xclk_right -source [get_pins {u_pll|u_pll50|altpll_component|pll|clk[2]}] \
  [get_ports {GPIO_CLKOUT_N0}]
create_generated_clock -name vga_dac_clk -invert -source [get_pins {u_pll|u_pll28|altpll_component|pll|clk[0]}] \
  [get_ports {oVGA_CLOCK}]

# Every crossing between these domains goes through a Cummings FIFO (Gray pointers, two-flop
# synchronizers) or a two-flop synchronizer: no timed paths between the groups.
set_clock_groups -asynchronous \
  -group {clk_mem sram_clk} \
  -group {clk_pu} \
  -group {clk_vga vga_dac_clk} \
  -group {pixclk_left} \
  -group {pixclk_right} \
  -group {clk_xclk xclk_left xclk_right} \
  -group {iCLK_50} \
  -group {iCLK_28}

# SSRAM (pipelined synchronous, registered inputs and outputs): setup/hold of its inputs and its
# clock-to-output, in ns relative to oSRAM_CLK. Values of a -200 speed grade part; check them.
set sram_out [get_ports {oSRAM_A[*] oSRAM_ADSC_N oSRAM_ADSP_N oSRAM_ADV_N oSRAM_BE_N[*] \
  oSRAM_CE1_N oSRAM_CE2 oSRAM_CE3_N oSRAM_GW_N oSRAM_OE_N oSRAM_WE_N SRAM_DQ[*]}]
set_output_delay -clock sram_clk -max 1.5 $sram_out
set_output_delay -clock sram_clk -min -0.5 $sram_out
set_input_delay -clock sram_clk -max 3.1 [get_ports {SRAM_DQ[*]}]
set_input_delay -clock sram_clk -min 1.5 [get_ports {SRAM_DQ[*]}]

# Camera data, relative to each PIXCLK (the sensor launches on the falling edge; the camera
# interface samples on the rising edge half a period later)
set_input_delay -clock pixclk_left  -clock_fall -max 3.0 [get_ports {GPIO_1[*]}]
set_input_delay -clock pixclk_left  -clock_fall -min 0.0 [get_ports {GPIO_1[*]}]
set_input_delay -clock pixclk_right -clock_fall -max 3.0 [get_ports {GPIO_0[*]}]
set_input_delay -clock pixclk_right -clock_fall -min 0.0 [get_ports {GPIO_0[*]}]

# Static or slow pins: push buttons, switches, LEDs, camera reset/trigger/serial bus, VGA syncs
# are registered on both sides or human-speed.
set_false_path -from [get_ports {iKEY[*] iSW[*]}]
set_false_path -to [get_ports {oLEDG[*] oLEDR[*]}]
