// One TRDB-D5M camera on a DE2-70 GPIO header, wired as Terasic's D5M kit wires it (the kit's
// DE2-70 reference design, TRDB-D5M CD, DE2_70_D5M_XVGA.v): D[11:0] on GPIO[11:0] in reverse
// order, LVAL on GPIO[17], FVAL on GPIO[18], PIXCLK into the header's clock input CLKIN_N,
// XCLKIN from the clock output CLKOUT_N, RESET_N on GPIO[14], TRIGGER on GPIO[15], the two-wire
// serial bus SCLK on GPIO[20] and SDATA on GPIO[19]. Every other header pin is left floating.
// The top builds the tristate pins from gpio_out/gpio_oe (one output enable per pin).
`default_nettype none

module d5m_header (
  /* verilator lint_off UNUSEDSIGNAL */  // inputs of the pins the FPGA drives or leaves floating
  input  wire [31:0] gpio_in,    // GPIO_0 or GPIO_1
  /* verilator lint_on UNUSEDSIGNAL */
  output wire [31:0] gpio_out,
  output wire [31:0] gpio_oe,
  input  wire        clkin_n,    // GPIO_CLKIN_N0/1: the sensor's PIXCLK
  output wire        clkout_n,   // GPIO_CLKOUT_N0/1: the sensor's XCLKIN
  // FPGA side
  output wire        pixclk,
  output wire        fval,
  output wire        lval,
  output wire [11:0] d,
  input  wire        xclkin,
  input  wire        reset_n,
  input  wire        trigger,
  input  wire        sclk_oe,    // open drain: 1 pulls SCLK low
  input  wire        sdata_oe,   // open drain: 1 pulls SDATA low
  output wire        sdata_in
);
  genvar i;
  generate
    for (i = 0; i < 12; i = i + 1) begin : g_d
      assign d[i] = gpio_in[11 - i];
    end
  endgenerate
  assign lval = gpio_in[17];
  assign fval = gpio_in[18];
  assign pixclk = clkin_n;
  assign clkout_n = xclkin;
  assign sdata_in = gpio_in[19];

  // Driven: RESET_N (14), TRIGGER (15); open drain: SDATA (19), SCLK (20); the rest floats.
  assign gpio_out = {11'd0, 1'b0, 1'b0, 3'd0, trigger, reset_n, 14'd0};
  assign gpio_oe  = {11'd0, sclk_oe, sdata_oe, 3'd0, 1'b1, 1'b1, 14'd0};
endmodule

`default_nettype wire
