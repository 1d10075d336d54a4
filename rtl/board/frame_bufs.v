// One camera's two frame buffers in the SSRAM, the double-buffered layout of the direct control
// (platform/direct_control.cpp, FrameBuffers) in hardware, in the controller's clock domain:
//   - a camera frame is captured only when a buffer is free (`can_capture`, the camera
//     interface's capture_en); its start takes the first free buffer, which the camera's write
//     port uses as its base (`write_base`) and which is complete when that port finishes a frame;
//   - the PU's read port of this camera takes the oldest complete buffer (`read_base`) and may
//     start its frame then (`read_go`, the controller's frame_go); the buffer is free again when
//     the read port finishes the frame;
//   - `ready`: a complete frame is there for the PU's next frame (combinational in the write port's
//     frame count, so it rises at the controller edge that completes the frame: the model's
//     completion time, which releases the PU);
//   - `display_base` is the buffer with the newest complete frame (before any, a buffer not being
//     written), what the VGA shows in the camera's display mode.
`default_nettype none

module frame_bufs #(
  parameter AW = 19
) (
  input  wire          clk,
  input  wire          rst_n,          // synchronous, active low
  input  wire [AW-1:0] base0,          // the two buffers' word addresses
  input  wire [AW-1:0] base1,
  input  wire          capture_start,  // pulse: the camera interface began a captured frame
  input  wire [15:0]   write_frames,   // frames the camera's write port completed (st_frames)
  input  wire [15:0]   read_frames,    // frames the PU's read port completed
  output wire          can_capture,
  output wire [AW-1:0] write_base,
  output wire [AW-1:0] read_base,
  output wire          read_go,
  output wire          ready,
  output wire [AW-1:0] display_base
);
  localparam FREE = 2'd0, WRITING = 2'd1, COMPLETE = 2'd2, READING = 2'd3;
  reg  [1:0]  st0, st1;
  reg  [15:0] tag0, tag1;      // camera frame held by each buffer (when has0/has1)
  reg         has0, has1;
  reg         wsel, rsel;      // buffer being written / read
  reg         assigned;        // the read port has a buffer for its current frame
  reg  [15:0] wseen, rseen;    // write/read frames accounted for
  reg  [15:0] captured;

  wire written  = write_frames != wseen;
  wire read_end = read_frames != rseen;
  wire oldest1  = st1 == COMPLETE && (st0 != COMPLETE || tag1 < tag0);
  wire any_done = st0 == COMPLETE || st1 == COMPLETE;

  assign can_capture = st0 == FREE || st1 == FREE;
  assign write_base  = wsel ? base1 : base0;
  assign read_base   = rsel ? base1 : base0;
  // Combinational in the completion: the controller must not start the next read frame from the
  // buffer just released in the cycle its last word went out.
  assign read_go     = assigned & ~read_end;
  assign ready       = assigned | any_done | written;
  assign display_base = (has1 && (!has0 || tag1 > tag0)) ? base1 :
                        has0 ? base0 : (st0 != WRITING ? base0 : base1);

  always @(posedge clk)
    if (!rst_n) begin
      st0 <= FREE;
      st1 <= FREE;
      has0 <= 1'b0;
      has1 <= 1'b0;
      tag0 <= 16'd0;
      tag1 <= 16'd0;
      wsel <= 1'b0;
      rsel <= 1'b0;
      assigned <= 1'b0;
      wseen <= 16'd0;
      rseen <= 16'd0;
      captured <= 16'd0;
    end else begin
      if (capture_start) begin
        wsel <= st0 != FREE;
        if (st0 == FREE) st0 <= WRITING;
        else st1 <= WRITING;
      end
      if (written) begin
        wseen <= wseen + 1'b1;
        captured <= captured + 1'b1;
        if (wsel) begin
          st1 <= COMPLETE;
          tag1 <= captured;
          has1 <= 1'b1;
        end else begin
          st0 <= COMPLETE;
          tag0 <= captured;
          has0 <= 1'b1;
        end
      end
      if (read_end) begin
        rseen <= rseen + 1'b1;
        assigned <= 1'b0;
        if (rsel) st1 <= FREE;
        else st0 <= FREE;
      end else if (!assigned && any_done) begin
        assigned <= 1'b1;
        rsel <= oldest1;
        if (oldest1) st1 <= READING;
        else st0 <= READING;
      end
    end
endmodule

`default_nettype wire
