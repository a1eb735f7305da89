# Hostile input and faults from the command line (included by CMakeLists.txt): every case
# must exit non-zero with a one-line reason, and no input is ever replaced.

# -o onto an input is refused for every command that reads a file, also through a link.
# sim_copy keeps sim.csv's bytes; after all refusals the two must still be equal.
add_test(NAME cli.keep_sim_copy COMMAND ${CMAKE_COMMAND} -E copy sim.csv sim_copy.csv
         WORKING_DIRECTORY "${work}")
set_tests_properties(cli.keep_sim_copy PROPERTIES FIXTURES_REQUIRED sim_csv FIXTURES_SETUP sim_copy)
file(CREATE_LINK sim.csv "${work}/sim_link.csv" SYMBOLIC)
set(refused "that is the input 'sim.csv'; refusing to overwrite it")
vgyro_cli_error_test(fuse_onto_input "-o sim.csv: ${refused}" fuse sim.csv -o sim.csv)
vgyro_cli_error_test(sweep_onto_input "-o sim_link.csv: ${refused}" sweep sim.csv -o sim_link.csv)
vgyro_cli_error_test(allan_onto_input "--curves sim.csv: ${refused}" allan sim.csv --curves sim.csv)
vgyro_cli_error_test(bode_onto_input "-o ./sim.csv: ${refused}" bode --from sim.csv -o ./sim.csv)
vgyro_cli_error_test(convert_onto_input "output sim_link.csv: ${refused}" convert sim.csv sim_link.csv)
set(refusals cli.fuse_onto_input cli.sweep_onto_input cli.allan_onto_input cli.bode_onto_input
    cli.convert_onto_input)
foreach(test IN LISTS refusals)
  set_tests_properties(${test} ${test}.exit_code PROPERTIES FIXTURES_REQUIRED sim_copy
                       FIXTURES_SETUP refusals_done)
endforeach()
add_test(NAME cli.refused_input_unchanged COMMAND ${CMAKE_COMMAND} -E compare_files sim.csv sim_copy.csv
         WORKING_DIRECTORY "${work}")
set_tests_properties(cli.refused_input_unchanged PROPERTIES FIXTURES_REQUIRED refusals_done)

# The simulated board: a missing device is not created as a file under /dev, and a duration
# beyond 2^62 samples does not wrap around to one sample.
vgyro_cli_error_test(stream_missing_device "/dev/ttyVGYRO_MISSING: no such device"
                     stream static --duration 1 --speed max -o /dev/ttyVGYRO_MISSING)
vgyro_cli_error_test(stream_duration_overflow "--duration 1e\\+300 s at 100 Hz is more than 2\\^62 samples"
                     stream static --duration 1e300 --speed max -o x.bin)

# A stream without line breaks ends at the 1 MiB line limit, quickly.
vgyro_cli_error_test(fuse_dev_zero "/dev/zero:1: line longer than 1 MiB" fuse /dev/zero --arw 1 --rrw 1)
set_tests_properties(cli.fuse_dev_zero cli.fuse_dev_zero.exit_code PROPERTIES TIMEOUT 10)

# More gyro columns than the limit stop before the data are read.
set(header "t")
set(row "0")
foreach(i RANGE 1 1000)
  string(APPEND header ",g${i}")
  string(APPEND row ",1")
endforeach()
file(WRITE "${work}/gyros1000.csv" "${header}\n${row}\n")
vgyro_cli_error_test(too_many_gyros "gyros1000.csv:1: at most 256 gyro channels, got 1000"
                     fuse gyros1000.csv --arw 1 --rrw 1)

# A .mat file cut short is an error naming what is missing, not zeros.
add_test(NAME cli.truncated_mat
         COMMAND sh -c "head -c 5000 sim.mat > cut.mat && '$<TARGET_FILE:vgyro-cli>' fuse cut.mat --arw 6 --rrw 100"
         WORKING_DIRECTORY "${work}")
set_tests_properties(cli.truncated_mat PROPERTIES FIXTURES_REQUIRED sim_mat
                     PASS_REGULAR_EXPRESSION "cut.mat: truncated: the compressed variable at byte 128 needs [0-9]+ bytes, the file has 5000")

# A bad noise value in the file's header is named by its header line, not by an option
# nobody gave.
file(WRITE "${work}/bad_noise_header.csv"
     "# arw_deg_per_sqrt_h=6,abc\n# rrw_deg_per_h_per_sqrt_h=100\nt,g1,g2\n0,1,2\n0.01,1,2\n0.02,1,2\n")
vgyro_cli_error_test(bad_noise_header "header line '# arw_deg_per_sqrt_h=6,abc': 'abc' is not a number"
                     fuse bad_noise_header.csv --q 1e4)
file(WRITE "${work}/negative_noise_header.csv"
     "# arw_deg_per_sqrt_h=6\n# rrw_deg_per_h_per_sqrt_h=100,-1\nt,g1,g2\n0,1,2\n0.01,1,2\n0.02,1,2\n")
vgyro_cli_error_test(negative_noise_header
                     "header line '# rrw_deg_per_h_per_sqrt_h=100,-1': gyro 2: RRW must be >= 0"
                     fuse negative_noise_header.csv --q 1e4)

# A raw capture read through the live frame parser: fuse prints the frame counts.
set(capture_format "binary:gyros=6,type=int16,order=le,sync=AA55,counter=16,checksum=crc16,scale=0.01")
vgyro_cli_test(stream_capture_for_fuse "streamed 400 samples" stream static --speed max --duration 4
               --format ${capture_format} -o capture.bin)
set_tests_properties(cli.stream_capture_for_fuse PROPERTIES FIXTURES_SETUP capture_bin)
vgyro_cli_test(fuse_capture "capture.bin: capture: 400 frames ok, 0 bad, 0 checksum failures.*\n# source: capture.bin \\(6 gyros, 400 samples at 100 Hz\\)"
               fuse capture.bin --format ${capture_format} --fs 100 --arw 6 --rrw 100 --q 1e4)
vgyro_cli_error_test(fuse_capture_column_option "--time-column does not apply to a raw capture"
                     fuse capture.bin --format ${capture_format} --fs 100 --time-column 1)
set_tests_properties(cli.fuse_capture cli.fuse_capture_column_option
                     cli.fuse_capture_column_option.exit_code PROPERTIES FIXTURES_REQUIRED capture_bin)

# Headless recording: a replayed capture through the frame parser into raw bytes + CSV.
file(MAKE_DIRECTORY "${work}/recordings")
vgyro_cli_test(record_replay "the source ended: recorded 400 samples to recordings/vgyro-record-[0-9-]+\\.csv and the raw bytes to recordings/vgyro-record-[0-9-]+\\.bin\nframes: 400 frames ok, 0 bad"
               record --replay capture.bin --format ${capture_format} --fs 100 -o recordings)
set_tests_properties(cli.record_replay PROPERTIES FIXTURES_REQUIRED capture_bin)
# A board reset in the stream: the 16-bit counter wraps (65535 -> 0, not a reset), then
# counter and time go back to 0 (a reset): two segments, none of it counted as lost.
file(WRITE "${work}/reset_capture.txt"
     "65534,0,1,2\n65535,0.01,1,2\n0,0.02,1,2\n1,0.03,1,2\n0,0,3,4\n1,0.01,3,4\n2,0.02,3,4\n")
file(MAKE_DIRECTORY "${work}/reset_recordings")
vgyro_cli_test(record_board_reset "frames: 7 frames ok, 0 bad, 0 checksum failures, 0 overlong lines, 0 bytes skipped, 0 dropped samples, 1 counter restarts, 1 board resets
segments: 2 \\(marked '# segment N' in the CSV; each may start its time again\\)
board reset at 0.03 s: new segment 2
"
               record --replay reset_capture.txt --format ascii:gyros=2,counter=16,time -o reset_recordings)
vgyro_cli_error_test(record_missing_port "/dev/ttyVGYRO_MISSING: cannot open: No such file or directory"
                     record --port /dev/ttyVGYRO_MISSING --format ${capture_format} -o recordings)
vgyro_cli_error_test(record_needs_format "record: give --format SPEC and -o DIR"
                     record --replay capture.bin -o recordings)
vgyro_cli_error_test(bode_too_many_gyros "at most 256 gyro channels, got 1000"
                     bode --gyros 1000 --arw 1 --rrw 1 --q 1e3)
vgyro_cli_error_test(simulate_too_many_gyros "at most 256 gyro channels, got 257"
                     simulate --gyros 257 --arw 1 --rrw 1 --fs 100 --duration 1 --input constant:1 -o x.csv)
# The simulation's rate profile is an input too.
vgyro_cli_error_test(simulate_onto_profile "-o profile.csv: that is the input 'profile.csv'; refusing"
                     simulate --gyros 2 --fs 100 --duration 3 --input profile:profile.csv --arw 1
                     --rrw 10 -o profile.csv)
vgyro_cli_error_test(stream_onto_profile "-o profile.csv: that is the input 'profile.csv'; refusing"
                     stream --gyros 2 --fs 100 --duration 1 --input profile:profile.csv --arw 1
                     --rrw 10 --speed max -o profile.csv)

# kill -9 during a recording leaves a CSV that reads back whole: all 400 samples of the
# capture, which arrived more than a second before the kill.
add_test(NAME cli.record_killed
         COMMAND sh "${CMAKE_CURRENT_SOURCE_DIR}/record_killed.sh" "$<TARGET_FILE:vgyro-cli>"
                 stream.txt "ascii:gyros=6,sep=comma,counter,time,reference,scale=1"
         WORKING_DIRECTORY "${work}")
set_tests_properties(cli.record_killed PROPERTIES FIXTURES_REQUIRED stream_txt TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "wrote killed/back.csv: 6 gyros, 400 samples")
