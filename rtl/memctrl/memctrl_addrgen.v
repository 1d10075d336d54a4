// Address generator of one controller port (models/memctrl/config.h, AddrGen): words_per_line
// consecutive words per line, lines line_stride words apart, lines_per_frame lines, then back to
// the frame start. The frame base is taken from `base` at each frame start (the BASE register is
// latched there), so firmware may move the next frame while this one runs. No multiplier: the
// line start is accumulated.
`default_nettype none

module memctrl_addrgen #(
  parameter AW = 19  // SSRAM word-address bits (512K words)
) (
  input  wire          clk,
  input  wire          rst_n,     // synchronous, active low
  input  wire          restart,   // back to a frame start (new geometry latched by the register block)
  input  wire          adv,       // the current address was used: step to the next word
  input  wire [AW-1:0] base,
  input  wire [AW-1:0] words_per_line,
  input  wire [AW-1:0] line_stride,
  input  wire [AW-1:0] lines_per_frame,
  output wire [AW-1:0] addr,         // address of the next word
  output wire          frame_start,  // the next word is the first of a frame
  output reg  [15:0]   frames        // frames completed (wraps)
);
  reg [AW-1:0] word, line, line_start;
  reg          at_start;

  wire [AW-1:0] line_base = at_start ? base : line_start;
  wire          line_last = word == words_per_line - 1'b1;
  wire          last_line = line == lines_per_frame - 1'b1;

  assign addr        = line_base + word;
  assign frame_start = at_start;

  always @(posedge clk)
    if (!rst_n || restart) begin
      word <= 0;
      line <= 0;
      line_start <= 0;
      at_start <= 1'b1;
      if (!rst_n) frames <= 0;
    end else if (adv) begin
      if (!line_last) begin
        word <= word + 1'b1;
        line_start <= line_base;
        at_start <= 1'b0;
      end else begin
        word <= 0;
        if (last_line) begin
          line <= 0;
          at_start <= 1'b1;
          frames <= frames + 1'b1;
        end else begin
          line <= line + 1'b1;
          line_start <= line_base + line_stride;
          at_start <= 1'b0;
        end
      end
    end
endmodule

`default_nettype wire
