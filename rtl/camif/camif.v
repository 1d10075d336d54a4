// D5M camera interface (thesis §3.1.1): captures the TRDB-D5M's parallel output, turns each
// 2x2 Bayer quad into one gray pixel, gray = (R + G2 + B) >> 2 from the 8 MSBs of the 12-bit
// samples, and writes 4 gray pixels per 32-bit word into its async FIFO. Twin of
// models/camera/camera_interface (tests/rtl/camif_equiv_test.cpp).
//
// Pins: the MT9P001 launches D, FVAL and LVAL on PIXCLK's falling edge; they are sampled on the
// rising edge (as Terasic's CCD_Capture does). A frame is the edges with FVAL high; its rows
// alternate G1/R (rows 0, 2, ...) and B/G2 (rows 1, 3, ...), LVAL high for each row's samples,
// the first sample of a row is G1 (or B), the second R (or G2), and so on in the order the sensor
// reads them out: the sensor's right-to-left readout and its mirroring (Read Mode 2) are the
// sensor's business, the interface packs pixels in arrival order, as the model does.
//
// Red-row line buffer: during a G1/R row the R samples go into a MAX_PIXELS x 8 memory (the
// thesis' 640 x 8 M4K block; synchronous read, so it maps to block RAM), and the row's quad count
// is the line width. During the following B/G2 row the B sample of quad q is held one PIXCLK
// while R[q] is read; at the G2 sample the gray pixel is formed and put in byte q % 4 of the
// word. A word is complete at its fourth pixel or at the line's last one (the rest of the last
// word stays zero, each line starts a new word): it is registered with winc at that edge, so the
// FIFO writes it on the next PIXCLK edge -- the model's word edge, one PIXCLK after the word's
// last G2 sample.
//
// capture_en is sampled at the frame's first edge (FVAL rising): a frame begun with it low
// writes nothing (the board's "no free frame buffer" / capture disabled). A word written while
// wfull is high is lost (the FIFO refuses it) and counted by an overflow pulse.
`default_nettype none

module camif #(
  parameter MAX_PIXELS = 1024,               // gray pixels per line (red-row buffer depth)
  parameter AW         = $clog2(MAX_PIXELS)  // red-row buffer address bits
) (
  input  wire          pixclk,
  input  wire          rst_n,       // asynchronous, active low (synchronized to pixclk by the top)
  // D5M pins
  input  wire          fval,
  input  wire          lval,
  /* verilator lint_off UNUSEDSIGNAL */  // the 4 LSBs are truncated (thesis §3.1.1)
  input  wire [11:0]   d,
  /* verilator lint_on UNUSEDSIGNAL */
  // control and status, pixclk domain
  input  wire          capture_en,  // sampled at FVAL rising
  output reg           frame_start, // one PIXCLK after the first edge of a captured frame
  output reg           frame_end,   // one PIXCLK after the last FVAL edge of a captured frame
  output reg           capturing,   // a captured frame is in progress
  output reg  [AW:0]   line_pixels, // gray pixels of the last G1/R row (the line width)
  output reg           too_wide,    // a row of this frame had more than MAX_PIXELS quads
  // write side of the async FIFO
  output reg  [31:0]   wdata,
  output reg           winc,
  input  wire          wfull,
  output reg           overflow     // pulse: the word offered at the last edge was refused
);
  reg         fval_q, lval_q;
  reg         row_odd;              // the current row is a B/G2 row
  reg         phase;                // 0: G1 or B sample, 1: R or G2 sample of the quad
  reg  [AW:0] quad;                 // quad (gray pixel) index within the row
  reg  [7:0]  red_mem [0:MAX_PIXELS-1];
  reg  [7:0]  red_q;                // R of the current quad, read at its B sample
  reg  [7:0]  blue_q;               // B of the current quad, held for one PIXCLK
  reg  [23:0] acc;                  // bytes 0..2 of the word being formed

  wire       lv          = fval & lval;
  wire       frame_begin = fval & ~fval_q;
  wire       active      = frame_begin ? capture_en : capturing;
  wire       blue_row    = frame_begin ? 1'b0 : row_odd;
  wire       in_buffer   = quad < MAX_PIXELS[AW:0];
  /* verilator lint_off UNUSEDSIGNAL */  // the >> 2 drops the sum's 2 LSBs
  wire [9:0] sum         = {2'b00, red_q} + {2'b00, d[11:4]} + {2'b00, blue_q};
  /* verilator lint_on UNUSEDSIGNAL */
  wire [7:0] gray        = sum[9:2];
  wire [1:0] lane        = quad[1:0];
  wire       last_quad   = quad + 1'b1 == line_pixels;

  // The word with `gray` in byte `lane`, bytes below it from acc, bytes above it zero.
  function [31:0] compose(input [23:0] a, input [7:0] g, input [1:0] l);
    case (l)
      2'd0:    compose = {24'd0, g};
      2'd1:    compose = {16'd0, g, a[7:0]};
      2'd2:    compose = {8'd0, g, a[15:0]};
      default: compose = {g, a};
    endcase
  endfunction

  always @(posedge pixclk or negedge rst_n) begin
    if (!rst_n) begin
      fval_q      <= 1'b0;
      lval_q      <= 1'b0;
      row_odd     <= 1'b0;
      phase       <= 1'b0;
      quad        <= {(AW+1){1'b0}};
      capturing   <= 1'b0;
      frame_start <= 1'b0;
      frame_end   <= 1'b0;
      line_pixels <= {(AW+1){1'b0}};
      too_wide    <= 1'b0;
      winc        <= 1'b0;
      wdata       <= 32'd0;
      acc         <= 24'd0;
      blue_q      <= 8'd0;
      overflow    <= 1'b0;
    end else begin
      fval_q      <= fval;
      lval_q      <= lv;
      capturing   <= fval & active;
      frame_start <= frame_begin & capture_en;
      frame_end   <= fval_q & ~fval & capturing;
      overflow    <= winc & wfull;
      winc        <= 1'b0;
      if (frame_begin) begin
        row_odd  <= 1'b0;
        too_wide <= 1'b0;
      end else if (lval_q & ~lv) begin
        row_odd <= ~row_odd;
      end
      if (lv) begin
        phase <= ~phase;
        if (phase) quad <= quad + 1'b1;
      end else begin
        phase <= 1'b0;
        quad  <= {(AW+1){1'b0}};
      end
      if (lv & active & ~blue_row & phase) begin  // R of a G1/R row: the line width so far
        line_pixels <= quad + 1'b1;
        if (!in_buffer) too_wide <= 1'b1;
      end
      if (lv & active & blue_row) begin
        if (!phase) begin
          blue_q <= d[11:4];
        end else if (lane == 2'd3 || last_quad) begin
          wdata <= compose(acc, gray, lane);
          winc  <= 1'b1;
        end else begin
          acc[8*lane +: 8] <= gray;
        end
      end
    end
  end

  // The line buffer: no reset (block RAM), written in G1/R rows, read one PIXCLK before the G2.
  always @(posedge pixclk) begin
    if (lv & active & ~blue_row & phase & in_buffer) red_mem[quad[AW-1:0]] <= d[11:4];
    if (lv & active & blue_row & ~phase & in_buffer) red_q <= red_mem[quad[AW-1:0]];
  end
endmodule

`default_nettype wire
