# CAN configuration of the paper's robot: an Ackermann-steered platform (wheelbase 0.9 m) with an IMU
# speaking SAE J1939 and a drive/steering controller with CANopen-style 11-bit ids.
#
# Schema (loaded strictly by daemon/config/can_config_loader: unknown keys are errors):
#   socket:    SocketCAN interface and receive options.
#   odometry:  kinematics, tick counters, steering handling and the IMU/wheel fusion of the integrator.
#   messages:  one entry per CAN message, the DBC BO_/SG_ tuple in YAML form:
#     name, id (hex ok), extended (29-bit id), fd (CAN FD), length (payload bytes the frame must have),
#     timeout_s (reported as timed out after this long without the message),
#     signals: name, start_bit, length (bits), byte_order (little_endian = DBC @1 Intel, start bit = LSB;
#              big_endian = DBC @0 Motorola, start bit = MSB in DBC sawtooth numbering), signed,
#              factor, offset (physical = raw * factor + offset, in `unit`), unit, target.
#   Targets (values are converted from `unit` to SI):
#     imu.angular_velocity.{x,y,z}     rad/s | deg/s
#     imu.linear_acceleration.{x,y,z}  m/s^2 | m/s2 | g
#     imu.orientation.{roll,pitch,yaw} rad | deg
#     wheel.left_speed, wheel.right_speed, wheel.speed (rear axle centre)   m/s | km/h | mm/s
#     wheel.steering_angle (virtual centre wheel, left positive)            rad | deg
#     wheel.left_ticks, wheel.right_ticks (raw counters, factor 1, offset 0) ticks
#     none (decoded but unused: status bytes, figures of merit)
#   Frames are REP 103 (x forward, y left, z up). Remap axes by choosing targets and flip a sign with a
#   negative factor (and negated offset).

socket:
  interface: can0
  receive_fd_frames: true       # CAN_RAW_FD_FRAMES; classic frames are still received
  receive_error_frames: true    # error frames give the bus state (bus-off, error-passive)
  receive_buffer_bytes: 0       # 0 = kernel default (SO_RCVBUF)
  filter_mapped_ids: true       # one exact CAN_RAW filter per message below

odometry:
  kinematics: ackermann         # ackermann | differential_drive
  wheelbase_m: 0.9              # front to rear axle
  max_steering_angle_deg: 35    # larger steering readings are rejected as bad input
  track_width_m: 0.6            # rear wheel track (used by differential_drive)
  steering_timeout_s: 0.2       # a speed is used only with a steering angle this recent
  max_tick_interval_s: 0.5      # tick counters further apart than this restart
  ticks:
    counter_bits: 16
    ticks_per_m: 1000.0
  integrator:
    buffer_capacity: 2000       # poses kept for interpolation (20 s at 100 Hz)
    imu_yaw_rate_weight: 1.0    # 1 = gyro yaw rate alone when fresh; 0 = wheels only
    imu_timeout_s: 0.1          # gyro older than this falls back to the wheel yaw rate
    max_step_s: 0.5             # longer gaps between wheel messages integrate no motion

messages:
  # J1939 PGN 61482 (0xF02A) Angular Rate, priority 3, source address 0xE2, 100 Hz.
  # Three u16 little-endian rates, 1/128 deg/s per bit, offset -250 deg/s; raw 0x7D00 = 0 deg/s.
  - name: imu_angular_rate
    id: 0x0CF02AE2
    extended: true
    length: 8
    timeout_s: 0.05
    signals:
      - {name: rate_x, start_bit: 0, length: 16, byte_order: little_endian, signed: false,
         factor: 0.0078125, offset: -250.0, unit: deg/s, target: imu.angular_velocity.x}
      - {name: rate_y, start_bit: 16, length: 16, byte_order: little_endian, signed: false,
         factor: 0.0078125, offset: -250.0, unit: deg/s, target: imu.angular_velocity.y}
      - {name: rate_z, start_bit: 32, length: 16, byte_order: little_endian, signed: false,
         factor: 0.0078125, offset: -250.0, unit: deg/s, target: imu.angular_velocity.z}
      - {name: figures_of_merit, start_bit: 48, length: 8, unit: "", target: none}
      - {name: latency, start_bit: 56, length: 8, factor: 0.5, unit: ms, target: none}

  # J1939 PGN 61485 (0xF02D) Acceleration, priority 2, source 0xE2, 100 Hz.
  # Lateral (y), longitudinal (x), vertical (z) as u16 little-endian, 0.01 m/s^2 per bit, offset -320.
  - name: imu_acceleration
    id: 0x08F02DE2
    extended: true
    length: 8
    timeout_s: 0.05
    signals:
      - {name: accel_lateral, start_bit: 0, length: 16, factor: 0.01, offset: -320.0, unit: m/s^2,
         target: imu.linear_acceleration.y}
      - {name: accel_longitudinal, start_bit: 16, length: 16, factor: 0.01, offset: -320.0, unit: m/s^2,
         target: imu.linear_acceleration.x}
      - {name: accel_vertical, start_bit: 32, length: 16, factor: 0.01, offset: -320.0, unit: m/s^2,
         target: imu.linear_acceleration.z}
      - {name: figures_of_merit, start_bit: 48, length: 8, unit: "", target: none}

  # J1939 PGN 61481 (0xF029) Slope Sensor Information 2: pitch and roll as 24-bit little-endian values,
  # 1/32768 deg per bit, offset -250 deg; 10 Hz.
  - name: imu_slope
    id: 0x0CF029E2
    extended: true
    length: 8
    timeout_s: 0.5
    signals:
      - {name: pitch, start_bit: 0, length: 24, factor: 3.0517578125e-05, offset: -250.0, unit: deg,
         target: imu.orientation.pitch}
      - {name: roll, start_bit: 24, length: 24, factor: 3.0517578125e-05, offset: -250.0, unit: deg,
         target: imu.orientation.roll}

  # Drive controller, CANopen TPDO1 of node 1 (0x180 + 1), 100 Hz: rear wheel ground speeds as signed
  # big-endian (Motorola) 16-bit values in mm/s. The model averages them into the rear axle speed.
  - name: rear_wheel_speeds
    id: 0x181
    extended: false
    length: 4
    timeout_s: 0.05
    signals:
      - {name: rear_left_speed, start_bit: 7, length: 16, byte_order: big_endian, signed: true,
         factor: 1.0, offset: 0.0, unit: mm/s, target: wheel.left_speed}
      - {name: rear_right_speed, start_bit: 23, length: 16, byte_order: big_endian, signed: true,
         factor: 1.0, offset: 0.0, unit: mm/s, target: wheel.right_speed}

  # Steering actuator, CANopen TPDO1 of node 5 (0x180 + 5), 50 Hz: virtual centre wheel angle,
  # signed little-endian 16-bit, 0.01 deg per bit, left positive; byte 2 is a status byte.
  - name: steering_angle
    id: 0x185
    extended: false
    length: 3
    timeout_s: 0.1
    signals:
      - {name: steering_angle, start_bit: 0, length: 16, byte_order: little_endian, signed: true,
         factor: 0.01, offset: 0.0, unit: deg, target: wheel.steering_angle}
      - {name: status, start_bit: 16, length: 8, unit: "", target: none}
