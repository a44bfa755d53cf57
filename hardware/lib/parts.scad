// The printed structural parts, each drawn where it sits in the assembly (see params.scad for the
// axes). parts.scad turns each one to its printing orientation.

// A hexagonal pocket for a lead-screw nut, axis along z from z = 0 to depth, one corner toward +y.
module nut_pocket(depth) {
  af = nut_af + 2 * nut_pocket_clearance;
  translate([0, 0, -0.01]) rotate([0, 0, 30]) cylinder(d = af / cos(30), h = depth + 0.01, $fn = 6);
}
// Room for a screw to turn: a bit over its major diameter.
screw_pass_d = screw_major_d + 2;

// Motor holes in a plate whose motor-side face is z = 0 (motor below, shaft up), the motor's body
// offset toward -y of this frame.
module motor_holes_at(depth) { motor_plate_holes(depth); }

// ---- Y supports -----------------------------------------------------------------------------------
// Screw axis along +y at x = 0, z = y_screw_z; the inner face (toward the gantry) is y = 0.
// The Y switch's mount screws into the rear supports' inner face above the screw, where the end
// block's rear face (solid above its nut pocket) presses the lever.
function y_switch_hole_z() = y_screw_z + bearing_od / 2 + wall + 4;
// The X switch's mount screws into the left end block's inner face below the lower X screw, the
// switch above the mount, in the carriage's path.
function x_switch_hole_z() = y_screw_z - nut_af / 2 / cos(30) + 5;

module y_support_rear() {
  zb = rail_t;  // sits on the rails
  top = y_switch_hole_z() + 16;
  plate_top = y_screw_z + motor_shaft_offset + motor_ear_w / 2 + wall;
  difference() {
    union() {
      translate([-21, rear_base_y0, zb]) cube([42, -rear_base_y0, 4]);                 // base
      translate([-bearing_od / 2 - wall, -support_t, zb]) cube([bearing_od + 2 * wall, support_t, top - zb]);
      translate([-21, rear_base_y0, zb]) cube([42, motor_plate_t, plate_top - zb]);   // motor plate
      for (s = [-1, 1]) translate([s > 0 ? 18 : -21, rear_base_y0, zb]) cube([3, -rear_base_y0 - support_t, 16]);
    }
    // bearing from the inner face, journal through
    translate([0, 0, y_screw_z]) rotate([90, 0, 0]) bearing_seat(support_t);
    // motor: its face is the plate's outer face; body upward (+z)
    translate([0, rear_base_y0, y_screw_z]) rotate([-90, 0, 0]) motor_holes_at(motor_plate_t);
    for (y = [corner_bolt_y(false), support_bolt2_y(false)]) translate([0, y, zb - 1]) cylinder(d = m4_clear, h = 6);
    translate([0, 1, y_switch_hole_z()]) rotate([90, 0, 0]) cylinder(d = m3_tap, h = 10);
  }
}

module y_support_front() {
  zb = rail_t;
  top = y_screw_z + bearing_od / 2 + wall;
  depth = front_base_y1 - y_inner_front;
  difference() {
    union() {
      translate([-21, 0, zb]) cube([42, depth, 4]);
      translate([-bearing_od / 2 - wall, 0, zb]) cube([bearing_od + 2 * wall, support_t, top - zb]);
      for (s = [-1, 1]) translate([s > 0 ? bearing_od / 2 + wall - 3 : -bearing_od / 2 - wall, 0, zb]) cube([3, depth, 12]);
    }
    translate([0, 0, y_screw_z]) rotate([-90, 0, 0]) bearing_seat(support_t);
    for (y = [corner_bolt_y(true), support_bolt2_y(true)])
      translate([0, y - y_inner_front, zb - 1]) cylinder(d = m4_clear, h = 6);
  }
}

// ---- Gantry end blocks ----------------------------------------------------------------------------
// Left block: x from -end_block_t (outer face) to 0 (inner face), centred on the gantry's y = 0.
// The Y nut presses into the rear face; the X bearings into the inner face; the X motors' plate
// stands off the outer face by the coupler's length.
module end_block(left = true) {
  d = end_block_d;
  z0 = y_screw_z - nut_af / 2 / cos(30) - 2;
  z1 = x_screw_z[1] + bearing_od / 2 + wall;
  xm = -drive_stack(0);  // the motors' mounting face
  difference() {
    union() {
      translate([-end_block_t, -d / 2, z0]) cube([end_block_t, d, z1 - z0]);
      if (left) {
        translate([xm, -d / 2, x_screw_z[0] - 2 * motor_shaft_offset - 6])
          cube([motor_plate_t, d, x_screw_z[1] - x_screw_z[0] + 4 * motor_shaft_offset + 12]);
        for (s = [-1, 1]) translate([xm, s > 0 ? d / 2 - 3 : -d / 2, x_screw_z[0] - 2 * motor_shaft_offset - 6])
          cube([-xm - end_block_t + 0.01, 3, x_screw_z[1] - x_screw_z[0] + 4 * motor_shaft_offset + 12]);
      }
    }
    // Y nut: pocket from the rear face, the screw passes through
    translate([-end_block_t / 2, -d / 2, y_screw_z]) rotate([-90, 0, 0]) nut_pocket(nut_len);
    translate([-end_block_t / 2, -d / 2 - 1, y_screw_z]) rotate([-90, 0, 0]) cylinder(d = screw_pass_d, h = d + 2);
    for (z = x_screw_z) {
      translate([0, 0, z]) rotate([0, -90, 0]) bearing_seat(end_block_t);
      // motors: the lower one's body hangs down, the upper one's stands up (-y of the motor frame)
      if (left) translate([xm, 0, z]) rotate([0, 90, 0]) rotate([0, 0, z == x_screw_z[0] ? 90 : -90])
        motor_holes_at(motor_plate_t);
    }
    // X switch mount: tapped hole in the inner face below the lower screw
    if (left) translate([1, 0, x_switch_hole_z()]) rotate([0, -90, 0]) cylinder(d = m3_tap, h = 10);
  }
}

// ---- X carriage with the Z frame ------------------------------------------------------------------
// Centred on x = 0; y = 0 is the X screws' plane; the Z frame reaches forward (+y).
function z_screw_y(i) = carriage_d / 2 + z_screw_dy[i];
function pen_y() = (z_screw_y(0) + z_screw_y(1)) / 2;
function z_motor_face() = z_top_arm_bottom + drive_stack(2);
function z_frame_y1() = z_screw_y(1) + bearing_od / 2 + wall + 3;  // +3: room for the motor nuts

module x_carriage() {
  w = carriage_w;
  zb = z_bottom_arm_top - z_frame_t;
  ztop = x_screw_z[1] + nut_af / 2 / cos(30) + wall;
  y1 = z_frame_y1();
  zm = z_motor_face();
  difference() {
    union() {
      translate([-w / 2, -carriage_d / 2, zb]) cube([w, carriage_d, ztop - zb]);
      translate([-w / 2, carriage_d / 2 - 0.01, zb]) cube([w, y1 - carriage_d / 2, z_frame_t]);            // bottom arm
      translate([-w / 2, carriage_d / 2 - 0.01, z_top_arm_bottom]) cube([w, y1 - carriage_d / 2, z_frame_t]); // top arm
      translate([-w / 2, carriage_d / 2 - 0.01, zm - motor_plate_t]) cube([w, y1 - carriage_d / 2, motor_plate_t]);
      // walls between the top arm and the motor plate, at the ends and beside the pen
      for (y = [carriage_d / 2, pen_y() - pen_d / 2 - 7.5, y1 - 3])
        translate([-w / 2, y, z_top_arm_bottom]) cube([w, 3, zm - z_top_arm_bottom]);
      // gussets joining the arms to the carriage
      for (x = [-w / 2, w / 2 - 3]) translate([x, carriage_d / 2 - 0.01, zb]) cube([3, 12, z_top_arm_bottom - zb]);
    }
    // X nuts: pockets from the left face, screws through
    for (z = x_screw_z) {
      translate([-w / 2, 0, z]) rotate([0, 90, 0]) rotate([0, 0, 90]) nut_pocket(nut_len);
      translate([-w / 2 - 1, 0, z]) rotate([0, 90, 0]) cylinder(d = screw_pass_d, h = w + 2);
    }
    for (i = [0, 1]) {
      y = z_screw_y(i);
      // far (lower) bearings from the bottom arm's top face, drive bearings from the top arm's bottom
      translate([0, y, z_bottom_arm_top]) rotate([180, 0, 0]) bearing_seat(z_frame_t);
      translate([0, y, z_top_arm_bottom]) bearing_seat(z_frame_t);
      // Z motors on top, shafts down; bodies away from the pen
      translate([0, y, zm]) rotate([180, 0, 0]) rotate([0, 0, i == 0 ? 180 : 0]) motor_holes_at(motor_plate_t);
    }
    // the pen passes through the arms and the motor plate
    translate([0, pen_y(), zb - 1]) cylinder(d = pen_d + 6, h = zm - zb + 2);
    // Z switch mount: tapped hole in the top arm's underside beside the pen
    translate([w / 2 - 7, pen_y() - 10, z_top_arm_bottom - 1]) cylinder(d = m3_tap, h = 8);
  }
}

// ---- Pen carriage (the Z carriage) ------------------------------------------------------------------
// Rides the two Z screws; its bottom face is z = 0, centred on x = 0, in the X carriage's y.
module pen_carriage() {
  h = pen_carriage_h;
  wx = nut_af + 2 * wall + 4;
  y0 = z_screw_y(0) - nut_af / 2 / cos(30) - wall;
  y1 = z_screw_y(1) + nut_af / 2 / cos(30) + wall;
  difference() {
    translate([-wx / 2, y0, 0]) cube([wx, y1 - y0, h]);
    for (i = [0, 1]) translate([0, z_screw_y(i), 0]) {
      rotate([0, 0, 90]) nut_pocket(nut_len);  // flats along y: more wall beside the pen
      translate([0, 0, -1]) cylinder(d = screw_pass_d, h = h + 2);
    }
    // the pen: a loose bore and an M3 thumb screw from the side to clamp it
    translate([0, pen_y(), -1]) cylinder(d = pen_d + 0.6, h = h + 2);
    translate([0, pen_y(), h / 2]) rotate([0, 90, 0]) cylinder(d = m3_tap, h = wx);
  }
}

// ---- Limit switch mount (one design for X, Y and Z) -------------------------------------------------
// An L: a tab with a slot for the M3 screw into the host part (the slot sets the trigger point) and
// an upright the switch screws to. Tab on z = 0; upright in the x-z plane at y = 0..3.
module switch_mount() {
  difference() {
    union() {
      translate([-switch_l / 2 - 2, 0, 0]) cube([switch_l + 4, 16, 3]);
      translate([-switch_l / 2 - 2, 0, 0]) cube([switch_l + 4, 3, switch_h + 3]);
    }
    hull() for (y = [7, 12]) translate([0, y, -1]) cylinder(d = m3_clear, h = 5);
    for (s = [-1, 1]) translate([s * switch_hole_pitch / 2, -1, 3 + switch_hole_y]) rotate([-90, 0, 0])
      cylinder(d = m2_tap, h = 5);
  }
}

// ---- Electronics: the Pico and the ULN2003 boards ---------------------------------------------------
function uln_cols() = min(uln_count, 3);
function uln_rows() = ceil(uln_count / 3);
function electronics_size() = [uln_cols() * (uln_l + 4) + 8, uln_rows() * (uln_w + 4) + pico_w + 16];

// Four discs (or holes) on a rectangle of hole centres, in 2D: the mount is made of extrusions,
// which CGAL joins in seconds where 28 cylinders took half a minute. Post n (0..4 * boards + 3) is
// turned by n/29 of a disc's segment, so no two posts' corners share an x or a y: where three
// corners lined up, OpenSCAD triangulated the plate's top face with a zero-area triangle.
module standoff_circles(spacing, d, fn, first_post) {
  for (k = [0:3]) translate([(k % 2 - 0.5) * spacing[0], (floor(k / 2) - 0.5) * spacing[1]])
    rotate((first_post + k) / 29 * 360 / 20) circle(d = d, $fn = fn);
}
function uln_pos(i) = [4 + (i % 3 + 0.5) * (uln_l + 4), 4 + (floor(i / 3) + 0.5) * (uln_w + 4)];
function pico_pos() = [electronics_size()[0] / 2, electronics_size()[1] - pico_w / 2 - 6];

// A plate for the foam board (four M3 screws or double-sided tape) with posts for the boards.
// One body: the solid posts are unioned with the plate (sunk 0.01 mm into it), then each screw hole
// is cut once through both. Holes cut separately in the plate and in a ring on top of it would
// leave two walls on one cylinder, which do not meet exactly once rounded, and the STL would get
// slivers and edges that are not shared by exactly two triangles.
module electronics_mount() {
  s = electronics_size();
  t = 2.5;
  post = 5;
  difference() {
    union() {
      linear_extrude(t) difference() {
        square([s[0], s[1]]);
        for (x = [5, s[0] - 5], y = [5, s[1] - 5]) translate([x, y]) circle(d = m3_clear, $fn = 16);
        for (i = [0:uln_count - 1]) translate(uln_pos(i))
          square([uln_l - 14, uln_w - 14], center = true);  // saves filament under the boards
      }
      translate([0, 0, t - 0.01]) linear_extrude(post + 0.01) {
        for (i = [0:uln_count - 1]) translate(uln_pos(i)) standoff_circles(uln_holes, m3_tap + 4, 20, 4 * i);
        translate(pico_pos()) standoff_circles(pico_holes, m2_tap + 4, 20, 4 * uln_count);
      }
    }
    translate([0, 0, -1]) linear_extrude(t + post + 2) {
      for (i = [0:uln_count - 1]) translate(uln_pos(i)) standoff_circles(uln_holes, m3_tap, 12, 4 * i);
      translate(pico_pos()) standoff_circles(pico_holes, m2_tap, 12, 4 * uln_count);
    }
  }
}
