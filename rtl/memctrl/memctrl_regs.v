// The controller's register block: the `memctrl` address map of platform/regmap.rdl, written by
// hand (peakrdl-regblock's SystemVerilog does not pass Yosys 0.23: docs/board.md), with the model's
// behaviour (models/memctrl/memctrl_regs.cpp):
//   CTRL        POLICY[1:0]; 3 is refused (SLVERR)
//   ERR_STATUS  sticky OVERFLOW[3:0] (write ports) / UNDERFLOW[15:12] (read ports) from `loss`
//   ERR_CLEAR   write 1s to clear
//   CYCLES      controller cycles since reset, BUSY_CYCLES burst cycles (low 32 bits)
//   PORT[p] at 0x100 + 0x20 p: BASE (latched by the address generator at each frame start; refused
//   if an enabled port's next frame would leave the SSRAM), WORDS_PER_LINE, STRIDE, LINES (latched
//   into the controller when ENABLE goes 0 -> 1, which restarts the address generator; refused if
//   empty or leaving the SSRAM), CTRL.ENABLE, WORDS, FRAMES, HIGH_WATER.
// Port 6 (VGA) comes out of reset enabled: 160 words per line, stride 160, 480 lines, base 0.
// Bus: Avalon-MM slave on the controller clock, word addresses (byte address / 4), fixed read
// latency 1 (readdatavalid), every access answered with a response (0 OKAY, 2 SLVERR: a refused
// write or an unmapped address) in the cycle after it.
`default_nettype none

module memctrl_regs #(
  parameter ASIZE = 5,
  parameter AW    = 19
) (
  input  wire             clk,
  input  wire             rst_n,            // synchronous, active low
  input  wire [6:0]       avs_address,      // word address within the block (0x000..0x1FC)
  input  wire             avs_read,
  input  wire             avs_write,
  input  wire [31:0]      avs_writedata,
  output reg  [31:0]      avs_readdata,
  output reg              avs_readdatavalid,
  output reg              avs_writeresponsevalid,
  output reg  [1:0]       avs_response,

  // To the controller (memctrl.v).
  output wire [1:0]       cfg_policy,
  output reg  [7:0]       cfg_enable,
  output wire [8*AW-1:0]  cfg_base,
  output wire [8*AW-1:0]  cfg_words_per_line,
  output wire [8*AW-1:0]  cfg_line_stride,
  output wire [8*AW-1:0]  cfg_lines_per_frame,
  output reg  [7:0]       port_restart,
  // From the controller and the FIFOs (all in this clock domain).
  input  wire             st_busy,
  input  wire             st_acc,
  input  wire [2:0]       st_acc_port,
  input  wire [8*16-1:0]  st_frames,
  input  wire [8*(ASIZE+1)-1:0] fifo_level,  // each port FIFO's write-side level
  input  wire [7:0]       loss,              // pulse: port p's producer/consumer lost a word
  output wire             err_irq            // pulse: a loss was noticed (the MEMCTRL_ERROR line)
);
  localparam [19:0] SRAM_WORDS = 20'd524288;
  localparam [31:0] VGA_WPL = 32'd160, VGA_LINES = 32'd480;  // the VGA port's power-up frame
  localparam [1:0]  OKAY = 2'b00, SLVERR = 2'b10;
  localparam [6:0]  A_CTRL = 7'h00, A_ERR_STATUS = 7'h01, A_ERR_CLEAR = 7'h02, A_CYCLES = 7'h03,
                    A_BUSY = 7'h04;

  reg [1:0]  policy;
  reg [3:0]  overflow, underflow;
  reg [31:0] cycles, busy_cycles;
  reg [AW-1:0] base [0:7];
  reg [31:0] wpl [0:7], stride [0:7], lines [0:7];       // as software wrote them
  reg [AW-1:0] g_wpl [0:7], g_stride [0:7], g_lines [0:7]; // latched at enable
  reg [31:0] words [0:7];
  reg [8*(ASIZE+1)-1:0] high_water;  // per port, like fifo_level

  // ---- Address decode.
  wire       in_port = avs_address[6];  // 0x100..0x1FC
  wire [2:0] q = avs_address[5:3];
  wire [2:0] r = avs_address[2:0];

  // ---- Frame-end check of a write: base + (lines-1) * stride + words_per_line <= SSRAM words.
  reg  [31:0] chk_base, chk_wpl, chk_stride, chk_lines;
  always @* begin
    chk_base = {{(32 - AW){1'b0}}, base[q]};
    chk_wpl = wpl[q];
    chk_stride = stride[q];
    chk_lines = lines[q];
    if (r == 3'd0) begin  // BASE: the new base with the latched geometry
      chk_base = {{(32 - AW){1'b0}}, avs_writedata[AW-1:0]};
      chk_wpl = {{(32 - AW){1'b0}}, g_wpl[q]};
      chk_stride = {{(32 - AW){1'b0}}, g_stride[q]};
      chk_lines = {{(32 - AW){1'b0}}, g_lines[q]};
      if (g_wpl[q] == 0) chk_wpl = {12'd0, SRAM_WORDS};       // 2**19 latched as 0
      if (g_lines[q] == 0) chk_lines = {12'd0, SRAM_WORDS};
    end
  end
  wire [19:0] lines_m1 = chk_lines[19:0] - 1'b1;  // used only when the frame is not too big
  wire        big = chk_lines > 1 && (chk_stride > {12'd0, SRAM_WORDS} || chk_lines > {12'd0, SRAM_WORDS});
  wire [39:0] span = lines_m1 * chk_stride[19:0];
  wire [41:0] frame_end = {2'b0, span} + {10'd0, chk_base} + {10'd0, chk_wpl};
  wire        fits = !big && frame_end <= {22'd0, SRAM_WORDS};
  wire        geometry_ok = chk_wpl != 0 && chk_lines != 0 && chk_stride >= chk_wpl && fits;

  wire wr_ctrl = avs_write && !in_port && avs_address == A_CTRL;
  wire wr_clear = avs_write && !in_port && avs_address == A_ERR_CLEAR;
  wire wr_base = avs_write && in_port && r == 3'd0;
  wire wr_pctrl = avs_write && in_port && r == 3'd4;
  wire enabling = wr_pctrl && avs_writedata[0] && !cfg_enable[q];
  wire refused = (wr_ctrl && avs_writedata[1:0] == 2'd3) || (wr_base && cfg_enable[q] && !fits) ||
                 (enabling && !geometry_ok);
  // Unmapped: beyond BUSY_CYCLES, a write to a read-only register, a read of ERR_CLEAR.
  wire top_ro = avs_address == A_ERR_STATUS || avs_address == A_CYCLES || avs_address == A_BUSY;
  wire mapped = in_port ? !(avs_write && r > 3'd4)
                        : avs_address <= A_BUSY && !(avs_write && top_ro) && !(avs_read && avs_address == A_ERR_CLEAR);

  // ---- Register writes and the hardware's counters.
  integer p;
  always @(posedge clk)
    if (!rst_n) begin
      policy <= 2'd0;
      overflow <= 4'd0;
      underflow <= 4'd0;
      cycles <= 0;
      busy_cycles <= 0;
      high_water <= 0;
      cfg_enable <= 8'b0100_0000;
      port_restart <= 8'd0;
      for (p = 0; p < 8; p = p + 1) begin
        base[p] <= 0;
        wpl[p] <= p == 6 ? VGA_WPL : 32'd0;
        stride[p] <= p == 6 ? VGA_WPL : 32'd0;
        lines[p] <= p == 6 ? VGA_LINES : 32'd0;
        g_wpl[p] <= p == 6 ? VGA_WPL[AW-1:0] : {AW{1'b0}};
        g_stride[p] <= p == 6 ? VGA_WPL[AW-1:0] : {AW{1'b0}};
        g_lines[p] <= p == 6 ? VGA_LINES[AW-1:0] : {AW{1'b0}};
        words[p] <= 0;
      end
    end else begin
      cycles <= cycles + 1'b1;
      busy_cycles <= busy_cycles + {31'd0, st_busy};
      if (st_acc) words[st_acc_port] <= words[st_acc_port] + 1'b1;
      for (p = 0; p < 8; p = p + 1)
        if (fifo_level[p*(ASIZE+1) +: ASIZE+1] > high_water[p*(ASIZE+1) +: ASIZE+1])
          high_water[p*(ASIZE+1) +: ASIZE+1] <= fifo_level[p*(ASIZE+1) +: ASIZE+1];
      overflow <= (overflow & ~(wr_clear ? avs_writedata[3:0] : 4'd0)) | loss[3:0];
      underflow <= (underflow & ~(wr_clear ? avs_writedata[15:12] : 4'd0)) | loss[7:4];
      port_restart <= 8'd0;
      if (wr_ctrl && !refused) policy <= avs_writedata[1:0];
      if (in_port && avs_write && !refused)
        case (r)
          3'd0: base[q] <= avs_writedata[AW-1:0];
          3'd1: wpl[q] <= avs_writedata;
          3'd2: stride[q] <= avs_writedata;
          3'd3: lines[q] <= avs_writedata;
          3'd4: begin
            cfg_enable[q] <= avs_writedata[0];
            if (enabling) begin
              g_wpl[q] <= wpl[q][AW-1:0];
              g_stride[q] <= stride[q][AW-1:0];
              g_lines[q] <= lines[q][AW-1:0];
              port_restart[q] <= 1'b1;
            end
          end
          default: ;
        endcase
    end
  assign err_irq = |loss;

  // ---- Read data and responses, one cycle after the access.
  reg [31:0] rd;
  always @* begin
    rd = 32'd0;
    if (in_port)
      case (r)
        3'd0: rd = {{(32 - AW){1'b0}}, base[q]};
        3'd1: rd = wpl[q];
        3'd2: rd = stride[q];
        3'd3: rd = lines[q];
        3'd4: rd = {31'd0, cfg_enable[q]};
        3'd5: rd = words[q];
        3'd6: rd = {16'd0, st_frames[q*16 +: 16]};
        default: rd = {{(31 - ASIZE){1'b0}}, high_water[q*(ASIZE+1) +: ASIZE+1]};
      endcase
    else
      case (avs_address)
        A_CTRL: rd = {30'd0, policy};
        A_ERR_STATUS: rd = {16'd0, underflow, 8'd0, overflow};
        A_CYCLES: rd = cycles;
        A_BUSY: rd = busy_cycles;
        default: rd = 32'd0;
      endcase
  end
  always @(posedge clk)
    if (!rst_n) begin
      avs_readdata <= 0;
      avs_readdatavalid <= 1'b0;
      avs_writeresponsevalid <= 1'b0;
      avs_response <= OKAY;
    end else begin
      avs_readdata <= avs_read ? rd : 32'd0;
      avs_readdatavalid <= avs_read;
      avs_writeresponsevalid <= avs_write;
      avs_response <= (avs_read || avs_write) && (refused || !mapped) ? SLVERR : OKAY;
    end

  assign cfg_policy = policy;
  genvar gp;
  generate
    for (gp = 0; gp < 8; gp = gp + 1) begin : g_out
      assign cfg_base[gp*AW +: AW] = base[gp];
      assign cfg_words_per_line[gp*AW +: AW] = g_wpl[gp];
      assign cfg_line_stride[gp*AW +: AW] = g_stride[gp];
      assign cfg_lines_per_frame[gp*AW +: AW] = g_lines[gp];
    end
  endgenerate
endmodule

`default_nettype wire
