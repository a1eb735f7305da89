# vgyro-cli end to end: real runs on generated data, and the exit code and one-line reason
# for bad input.
set(cli $<TARGET_FILE:vgyro-cli>)
set(work "${CMAKE_CURRENT_BINARY_DIR}")

function(vgyro_cli_test name pattern)
  add_test(NAME cli.${name} COMMAND ${cli} ${ARGN} WORKING_DIRECTORY "${work}")
  set_tests_properties(cli.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${pattern}")
endfunction()

function(vgyro_cli_error_test name pattern)
  vgyro_cli_test(${name} "${pattern}" ${ARGN})
  # The command must fail as well as say why: the same run must exit non-zero.
  add_test(NAME cli.${name}.exit_code COMMAND ${cli} ${ARGN} WORKING_DIRECTORY "${work}")
  set_tests_properties(cli.${name}.exit_code PROPERTIES WILL_FAIL TRUE)
endfunction()

file(WRITE "${work}/bad_field.csv" "time_s,g1,g2,g3\n0,1,2,3\n0.01,1,abc,3\n")
file(WRITE "${work}/short_row.csv" "time_s,g1,g2,g3\n0,1,2,3\n0.01,1,2\n")
file(WRITE "${work}/one_gyro.csv" "time_s,g1\n0,1\n0.01,2\n")
file(WRITE "${work}/no_time.csv" "1,2,3\n4,5,6\n7,8,9\n")
# A recording with a board reset (the recorders' marker line before segment 2, line 6).
file(WRITE "${work}/segments.csv"
     "time_s,g1,g2,g3\n0,1,2,3\n0.01,1,2,3\n0.02,1,2,3\n0.03,1,2,3\n"
     "# segment 2: board reset after time_s=0.03 s, the samples below start again\n"
     "0,4,5,6\n0.01,4,5,6\n0.02,4,5,6\n")

vgyro_cli_test(simulate_preset "wrote sim.csv: 6 gyros, 12000 samples at 200 Hz"
               simulate table5-turntable-swing --seed 5 -o sim.csv)
vgyro_cli_test(simulate_custom "wrote custom.csv: 3 gyros, 2000 samples at 100 Hz"
               simulate --gyros 3 --fs 100 --duration 20 --input sine:10,0.5 --arw 2,3,4
               --rrw 50 --corr 0.2 -o custom.csv)
set_tests_properties(cli.simulate_custom PROPERTIES FIXTURES_SETUP custom_csv)
set_tests_properties(cli.simulate_preset PROPERTIES FIXTURES_SETUP sim_csv)
vgyro_cli_test(fuse_table "differencing.*mean of gyros" fuse sim.csv --q 1e3,1e5)
vgyro_cli_test(fuse_custom_reads_header_noise "gyro3" fuse custom.csv --q 1e4 --csv)
vgyro_cli_test(fuse_output "wrote fused rates to fused.csv" fuse sim.csv --q 1e4 -o fused.csv)
# The swing's amplitude is 40 deg * 2 pi * 0.25 Hz = 62.83 deg/s; the fitted column shows it.
vgyro_cli_test(fuse_fitted_sine "sine amplitude \\[deg/s\\].*\ndirect +1e\\+06 +[-0-9.e]+ +62\\.8"
               fuse sim.csv --q 1e6 --reference fitted-sine)
vgyro_cli_test(sweep_markdown "\\| direct +\\| +100 \\|" sweep sim.csv --q 1e2,1e4 --markdown)
vgyro_cli_test(bode_table "differencing" bode --arw 6 --rrw 100 --q 1e3,1e5 -o bode.csv)
set_tests_properties(cli.fuse_table cli.fuse_output cli.sweep_markdown cli.fuse_fitted_sine PROPERTIES
                     FIXTURES_REQUIRED sim_csv)
set_tests_properties(cli.fuse_custom_reads_header_noise PROPERTIES FIXTURES_REQUIRED custom_csv)

vgyro_cli_error_test(bad_field "bad_field.csv:3:3: expected a number, found 'abc'"
                     fuse bad_field.csv --arw 1 --rrw 1)
vgyro_cli_error_test(short_row "short_row.csv:3:.*expected 4 fields" fuse short_row.csv --arw 1 --rrw 1)
vgyro_cli_error_test(segments_need_a_choice
                     "segments.csv:6: a board reset starts segment 2 here.*--segment N"
                     fuse segments.csv --arw 1 --rrw 1)
# Segment 2 alone: its 3 samples.
vgyro_cli_test(segment_two "wrote segment2.csv: 3 gyros, 3 samples at 100 Hz"
               convert segments.csv segment2.csv --segment 2)
vgyro_cli_test(segment_two_note "segments.csv: segment 2 of 2 .1 board reset."
               convert segments.csv segment2_again.csv --segment 2)
vgyro_cli_error_test(segment_beyond "segment 3 asked for, the file has 2"
                     convert segments.csv segment3.csv --segment 3)
vgyro_cli_error_test(segment_not_for_mat "--segment.*CSV"
                     convert sim.mat sim_segment.csv --segment 1)
set_tests_properties(cli.segment_not_for_mat cli.segment_not_for_mat.exit_code
                     PROPERTIES FIXTURES_REQUIRED sim_mat)
vgyro_cli_error_test(one_gyro "at least 2 gyro" fuse one_gyro.csv --arw 1 --rrw 1)
vgyro_cli_error_test(no_time_no_fs "sample rate" fuse no_time.csv --arw 1 --rrw 1)
vgyro_cli_error_test(unknown_column "unknown column 'gyro9'" fuse sim.csv --gyro-columns gyro1_dps,gyro9)
vgyro_cli_error_test(wrong_channel_count "give one value or 6" fuse sim.csv --arw 1,2)
vgyro_cli_error_test(fs_not_positive "fs must be > 0|sample rate" fuse no_time.csv --fs -5 --arw 1 --rrw 1)
vgyro_cli_error_test(q_not_positive "q_omega must be > 0" fuse sim.csv --q 0)
vgyro_cli_error_test(n_below_two "at least 2 gyros" bode --gyros 1 --arw 1 --rrw 1)
vgyro_cli_error_test(no_noise_parameters "no noise parameters" fuse no_time.csv --fs 100)
vgyro_cli_error_test(unknown_option "unknown option --bogus" fuse sim.csv --bogus)
vgyro_cli_error_test(bad_correlation "positive definite" simulate --gyros 4 --corr -0.5 --arw 1 --rrw 1 -o x.csv)
set_tests_properties(cli.unknown_column cli.wrong_channel_count cli.q_not_positive
                     cli.unknown_option cli.unknown_column.exit_code
                     cli.wrong_channel_count.exit_code cli.q_not_positive.exit_code
                     cli.unknown_option.exit_code PROPERTIES FIXTURES_REQUIRED sim_csv)

# MATLAB files: the simulated CSV converted to .mat, then fused from the .mat.
vgyro_cli_test(convert_to_mat "wrote sim.mat: 6 gyros, 12000 samples at 200 Hz" convert sim.csv sim.mat)
set_tests_properties(cli.convert_to_mat PROPERTIES FIXTURES_REQUIRED sim_csv FIXTURES_SETUP sim_mat)
vgyro_cli_test(fuse_mat "differencing.*mean of gyros" fuse sim.mat --arw 6 --rrw 100 --q 1e3)
vgyro_cli_test(convert_mat_to_csv "wrote back.csv: 6 gyros, 12000 samples at 200 Hz" convert sim.mat back.csv)
vgyro_cli_error_test(mat_bad_variable "sim.mat: variable 'gyros' not found \\(variables: vgyro"
                     fuse sim.mat --mat-var gyros --arw 1 --rrw 1)
set_tests_properties(cli.fuse_mat cli.convert_mat_to_csv cli.mat_bad_variable
                     cli.mat_bad_variable.exit_code PROPERTIES FIXTURES_REQUIRED sim_mat)

# allan --fused: a static array whose RRW shows within the record; the noise fitted from
# it feeds both filters, whose output curves join the table and the --curves file.
vgyro_cli_test(simulate_static_array "wrote static3.csv: 3 gyros, 200000 samples at 10 Hz"
               simulate --gyros 3 --fs 10 --duration 20000 --input constant:0 --arw 2
               --rrw 400,800,1200 --seed 4 -o static3.csv)
set_tests_properties(cli.simulate_static_array PROPERTIES FIXTURES_SETUP static3_csv)
vgyro_cli_test(allan_fused "fused outputs: direct at q_omega = 1000 deg/h.*as fitted here.*\ndirect +[0-9.]+ +[0-9.]+.*\ndifferencing +[0-9.]+"
               allan static3.csv --fused --q 1e3 --curves fused_adev.csv)
vgyro_cli_error_test(allan_fused_needs_q "--fused needs --q" allan static3.csv --fused)
set_tests_properties(cli.allan_fused cli.allan_fused_needs_q cli.allan_fused_needs_q.exit_code
                     PROPERTIES FIXTURES_REQUIRED static3_csv)

# The paper's Table 2: from a zero start without initial uncertainty, q_omega = 10 keeps
# only the DC gain sigma_omega^2 / (sigma_omega^2 + sigma_b^2 / N) = 6/7 of 25 deg/s.
vgyro_cli_test(paper_table2_attenuation "\ndirect +10 +21\\.[34]"
               sweep "${PROJECT_SOURCE_DIR}/sample-data/table2-constant.csv" --q 1e8,10
               --init zero --p0-bias 1e-9 --p0-rate 1e-9)

# A user's rate profile: 0 deg/s until 1 s, a ramp to 10 deg/s at 2 s, held after.
file(WRITE "${work}/profile.csv" "# turntable programme\ntime_s,rate_dps\n0,0\n1,0\n2,10\n")
file(WRITE "${work}/bad_profile.csv" "time_s,rate_dps\n0,0\n1,abc\n")
vgyro_cli_test(simulate_profile "wrote profiled.csv: 2 gyros, 300 samples at 100 Hz"
               simulate --gyros 2 --fs 100 --duration 3 --input profile:profile.csv --arw 1
               --rrw 10 -o profiled.csv)
vgyro_cli_error_test(bad_profile "bad_profile.csv:3: rate: expected a number, got 'abc'"
                     simulate --input profile:bad_profile.csv --arw 1 --rrw 1 -o x.csv)

# Every CSV reading option from the command line. raw.txt: semicolons, no header, '%'
# comments, ADC counts and a bad line. Line 3 (t = 0.01 s) has gyros 4 and 2 = 310 and 110
# counts: 310 * 0.5 + 1 = 156 and 110 * 0.5 - 1 = 54 deg/s, reference 7 (column 5); line 2:
# 300 * 0.5 + 1 = 151 and 100 * 0.5 - 1 = 49.
file(WRITE "${work}/raw.txt"
     "% logger v2\n0;100;200;300;7\n0.01;110;190;310;7\n0.02;x;200;300;7\n0.04;100;210;290;7\n0.05;100;200;300;7\n")
set(raw_options --delimiter semicolon --header no --comment % --time-column 1
    --reference-column 5 --gyro-columns 4,2 --scale 0.5 --offset 1,-1 --skip-bad-lines)
vgyro_cli_test(csv_options_reach_the_reader "wrote raw_out.csv: 2 gyros, 4 samples at 100 Hz"
               convert raw.txt raw_out.csv ${raw_options})
vgyro_cli_test(skip_bad_lines_reports "raw.txt: 1 bad lines skipped \\(first: 4\\)\nvgyro-cli: raw.txt: time stamps: 1 gaps \\(steps > 1.5 sample periods\\), 0 steps not increasing, max jitter [0-9.e-]+ s"
               convert raw.txt raw_skipped.csv ${raw_options})
set_tests_properties(cli.csv_options_reach_the_reader PROPERTIES FIXTURES_SETUP raw_out)
add_test(NAME cli.csv_options_values COMMAND ${CMAKE_COMMAND} -E cat raw_out.csv WORKING_DIRECTORY "${work}")
set_tests_properties(cli.csv_options_values PROPERTIES FIXTURES_REQUIRED raw_out
                     PASS_REGULAR_EXPRESSION "time_s,gyro1_dps,gyro2_dps,reference_dps\n0,151,49,7\n0.01,156,54,7\n0.04,146,49,7\n")
vgyro_cli_error_test(bad_delimiter "--delimiter: expected comma, semicolon, tab or whitespace, got 'pipe'"
                     convert raw.txt x.csv --delimiter pipe)
vgyro_cli_error_test(bad_header_value "--header: expected yes or no, got 'maybe'"
                     convert raw.txt x.csv --header maybe)
vgyro_cli_error_test(column_zero "--time-column: column numbers count from 1"
                     convert raw.txt x.csv --time-column 0)
vgyro_cli_error_test(scale_wrong_count "raw.txt: 3 scale values given for 4 gyro channels"
                     convert raw.txt x.csv --comment % --time-column 1 --skip-bad-lines --scale 1,2,3)
vgyro_cli_error_test(header_forced_off "sim.csv:6:1: expected a number, found 'time_s'"
                     convert sim.csv x.csv --header no)
# Without the reference and the time column, both are gyros: 8 channels at the given fs.
vgyro_cli_test(no_time_no_reference "# source: sim.csv \\(8 gyros, 12000 samples at 200 Hz\\)"
               fuse sim.csv --time-column none --reference-column none --fs 200 --arw 6 --rrw 100 --q 1e4)
vgyro_cli_test(sweep_gyro_columns "# source: sim.csv \\(2 gyros.*\ngyro3 .*\ngyro1 "
               sweep sim.csv --gyro-columns 4,2 --arw 6 --rrw 100 --q 1e4)
vgyro_cli_error_test(csv_option_for_mat "--delimiter applies to CSV files only"
                     fuse sim.mat --delimiter tab --arw 6 --rrw 100)
vgyro_cli_error_test(mat_option_for_csv "--mat-var applies to .mat files only"
                     fuse sim.csv --mat-var vgyro)
set_tests_properties(cli.header_forced_off cli.header_forced_off.exit_code cli.no_time_no_reference
                     cli.sweep_gyro_columns cli.mat_option_for_csv cli.mat_option_for_csv.exit_code
                     PROPERTIES FIXTURES_REQUIRED sim_csv)
set_tests_properties(cli.csv_option_for_mat cli.csv_option_for_mat.exit_code PROPERTIES
                     FIXTURES_REQUIRED sim_mat)
# The simulated array board: unpaced captures to files, checked frame by frame.
set(check_capture "${CMAKE_CURRENT_SOURCE_DIR}/check_stream_capture.cmake")
set(binary_format "binary:gyros=6,type=int16,order=be,sync=AA55,counter=16,checksum=crc16,scale=0.01")
vgyro_cli_test(stream_ascii_file
               "streamed 400 samples \\(2 s at 200 Hz\\), [0-9]+ bytes as ascii:gyros=6,sep=comma,counter,time,reference,scale=1 to stream.txt"
               stream table5-turntable-swing --speed max --duration 2 -o stream.txt)
# 6 gyros + counter + time + reference per line
add_test(NAME cli.stream_ascii_file_check COMMAND ${CMAKE_COMMAND} -DFILE=${work}/stream.txt
         -DLINES=400 -DFIELDS=9 -P ${check_capture})
vgyro_cli_test(stream_binary_file "streamed 300 samples \\(3 s at 100 Hz\\), 5400 bytes"
               stream static --speed max --duration 3 --format ${binary_format} -o stream.bin)
# sync 2 + counter 2 + 6 x int16 + CRC 2 = 18 bytes per frame
add_test(NAME cli.stream_binary_file_check COMMAND ${CMAKE_COMMAND} -DFILE=${work}/stream.bin
         -DFRAME_BYTES=18 -DFRAMES=300 -DSYNC=AA55 -P ${check_capture})
set_tests_properties(cli.stream_ascii_file PROPERTIES FIXTURES_SETUP stream_txt)
set_tests_properties(cli.stream_ascii_file_check PROPERTIES FIXTURES_REQUIRED stream_txt)
set_tests_properties(cli.stream_binary_file PROPERTIES FIXTURES_SETUP stream_bin)
set_tests_properties(cli.stream_binary_file_check PROPERTIES FIXTURES_REQUIRED stream_bin)
# Paced at 20 x real time: 1 s of a 100 Hz array to standard output, summary on stderr.
vgyro_cli_test(stream_paced_stdout "\n99,0.99,[^\n]*\nstreamed 100 samples"
               stream --gyros 3 --fs 100 --input sine:10,1 --arw 1 --rrw 10 --duration 1 --speed 20)
# An endless stream into a reader that stops after 1000 bytes ends cleanly with a message.
add_test(NAME cli.stream_reader_closes
         COMMAND sh -c "'$<TARGET_FILE:vgyro-cli>' stream static --speed max | head -c 1000 >/dev/null")
set_tests_properties(cli.stream_reader_closes PROPERTIES TIMEOUT 30
                     PASS_REGULAR_EXPRESSION "the reader closed standard output after [0-9]+ samples")
vgyro_cli_error_test(stream_bad_format
                     "frame format 'binary:gyros=6,type=int8': key 'type': 'int8' is not a sample type; expected int16, int32 or float32"
                     stream static --duration 1 --format binary:gyros=6,type=int8 -o x.bin)
vgyro_cli_error_test(stream_gyro_mismatch "--format has gyros=4 but the simulated array has 6 gyros"
                     stream static --duration 1 --format ascii:gyros=4 -o x.txt)
vgyro_cli_error_test(stream_bad_speed "--speed: expected a positive number or max, got '0'"
                     stream static --duration 1 --speed 0 -o x.txt)
# The swing reaches 62.8 deg/s: int16 counts of 0.001 deg/s reach only 32.767 deg/s.
vgyro_cli_error_test(stream_value_does_not_fit "does not fit 16-bit counts at 0.001 deg/s per count"
                     stream table5-turntable-swing --speed max --duration 1 -o x.bin
                     --format binary:gyros=6,type=int16,scale=0.001)
vgyro_cli_error_test(stream_unwritable "no-such-dir/x.txt" stream static --duration 1 -o no-such-dir/x.txt)
vgyro_cli_error_test(stream_bad_baud "--baud: 12345 is not a standard rate"
                     stream static --duration 1 --baud 12345)

# tune: the best q_omega by reference and by likelihood, as JSON that a JSON parser reads
# (CMake's string(JSON)) with the documented fields; the aligned table; the refusals.
set(check_tune "${CMAKE_CURRENT_SOURCE_DIR}/check_tune_json.cmake")
add_test(NAME cli.tune_json_reference
         COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DFILE=sim.csv -DBY=reference -DCRITERION=sigma
                 -P ${check_tune} WORKING_DIRECTORY "${work}")
add_test(NAME cli.tune_json_likelihood
         COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DFILE=sim.csv -DBY=likelihood
                 -DCRITERION=likelihood "-DEXTRA=--span 10:60 --range 1e2:1e8" -P ${check_tune}
                 WORKING_DIRECTORY "${work}")
vgyro_cli_test(tune_table "q_omega \\[deg/h\\] +RMS error \\[deg/s\\] +point\n.*golden section.*\nbest q_omega: [0-9.e+]+ deg/h, RMS error \\[deg/s\\] [0-9.]+\n"
               tune sim.csv --by reference --criterion rms --points 11)
vgyro_cli_error_test(tune_needs_by "tune: give --by reference or --by likelihood" tune sim.csv)
vgyro_cli_error_test(tune_criterion_with_likelihood "--criterion applies to --by reference only"
                     tune sim.csv --by likelihood --criterion rms)
vgyro_cli_error_test(tune_needs_reference "q_omega by sigma needs a reference"
                     tune sim.csv --by reference --reference none)
vgyro_cli_error_test(tune_bad_range "the lower end must be below the upper end"
                     tune sim.csv --by likelihood --range 1e5:1e3)
set_tests_properties(cli.tune_json_reference cli.tune_json_likelihood cli.tune_table
                     cli.tune_needs_by cli.tune_needs_by.exit_code
                     cli.tune_criterion_with_likelihood cli.tune_criterion_with_likelihood.exit_code
                     cli.tune_needs_reference cli.tune_needs_reference.exit_code
                     cli.tune_bad_range cli.tune_bad_range.exit_code
                     PROPERTIES FIXTURES_REQUIRED sim_csv)

# The paper's zero start, x = 0 and P0 = 0, is accepted end to end; past the start-up
# transient (span from 20 s) q_omega = 10 keeps 6/7 of 25 deg/s = 21.43 deg/s.
vgyro_cli_test(paper_zero_start "\ndirect +1e\\+08 +2[45]\\.9[0-9]*.*\ndirect +10 +21\\.4[0-9]* "
               sweep "${PROJECT_SOURCE_DIR}/sample-data/table2-constant.csv" --q 1e8,10
               --init zero --p0-bias 0 --p0-rate 0 --span 20:100)
# The random-walk input: its true rate is in the reference column.
vgyro_cli_test(simulate_random_walk "wrote walk.csv: 6 gyros, 2000 samples at 200 Hz"
               simulate --gyros 6 --fs 200 --duration 10 --input random-walk:1e4 --arw 6.2
               --rrw 100 --seed 3 -o walk.csv)
vgyro_cli_error_test(random_walk_bad_q "random walk q_omega must be finite and > 0"
                     simulate --gyros 2 --duration 1 --input random-walk:0 --arw 1 --rrw 1 -o x.csv)

include(hostile_input.cmake)

# The adaptive direct model: the mixed preset (listed by simulate --help), an 'adaptive' row
# without bandwidth in fuse and sweep, its columns in -o, and its options checked.
vgyro_cli_test(simulate_lists_mixed "\n  mixed: Mixed motion" simulate --help)
vgyro_cli_test(simulate_mixed "wrote mixed.csv: 6 gyros, 24000 samples at 200 Hz \\(120 s\\)"
               simulate mixed --seed 2 -o mixed.csv)
set_tests_properties(cli.simulate_mixed PROPERTIES FIXTURES_SETUP mixed_csv)
vgyro_cli_test(fuse_adaptive_row
               "# adaptive: q_omega bank 1 \\.\\. 1e\\+07 deg/h, 3 models per decade, switch rate 0\\.05 /s.*\ndifferencing +- .*\nadaptive +- +[-0-9.e]+ +[-0-9.e]+ +[0-9.e]+ +[0-9.e]+ +[0-9.e]+ +[0-9.e]+ +n/a\ngyro1 "
               fuse mixed.csv --q 1e4 --adaptive --adaptive-bank 1:1e7 --adaptive-per-decade 3
               --adaptive-switch-rate 0.05)
vgyro_cli_test(sweep_adaptive_row "\n\\| adaptive +\\| +- \\|" sweep mixed.csv --q 1e2,1e4 --adaptive --markdown)
vgyro_cli_test(fuse_adaptive_output "wrote fused rates to mixed_fused.csv"
               fuse mixed.csv --q 1e4 --adaptive -o mixed_fused.csv)
add_test(NAME cli.fuse_adaptive_output_header COMMAND ${CMAKE_COMMAND} -E cat mixed_fused.csv
         WORKING_DIRECTORY "${work}")
set_tests_properties(cli.fuse_adaptive_output_header PROPERTIES PASS_REGULAR_EXPRESSION
  "\ntime_s,reference_dps,direct_dps,differencing_dps,adaptive_dps,adaptive_q_omega_deg_h,mean_of_gyros_dps,direct_error_dps,differencing_error_dps,adaptive_error_dps\n"
  FIXTURES_REQUIRED mixed_fused)
set_tests_properties(cli.fuse_adaptive_output PROPERTIES FIXTURES_SETUP mixed_fused)
vgyro_cli_error_test(adaptive_option_without_adaptive "--adaptive-switch-rate: only with --adaptive"
                     fuse mixed.csv --adaptive-switch-rate 1)
vgyro_cli_error_test(adaptive_bank_reversed "--adaptive options: .*0 < min <= max"
                     fuse mixed.csv --adaptive --adaptive-bank 1e4:10)
vgyro_cli_error_test(adaptive_bank_not_a_range "--adaptive-bank: expected QMIN:QMAX"
                     sweep mixed.csv --adaptive --adaptive-bank 100)
set_tests_properties(cli.fuse_adaptive_row cli.sweep_adaptive_row cli.fuse_adaptive_output
                     cli.adaptive_option_without_adaptive cli.adaptive_option_without_adaptive.exit_code
                     cli.adaptive_bank_reversed cli.adaptive_bank_reversed.exit_code
                     cli.adaptive_bank_not_a_range cli.adaptive_bank_not_a_range.exit_code
                     PROPERTIES FIXTURES_REQUIRED mixed_csv)

# The version printed (and read by help2man for the man page) is the project's.
vgyro_cli_test(version "^vgyro-cli ${PROJECT_VERSION}\n$" --version)

# vgyro-cli record over a pseudo-terminal with serial faults injected, counts checked.
vgyro_add_test(record_faults_test.cpp vgyro::stream)
target_compile_definitions(vgyro_record_faults_test PRIVATE VGYRO_CLI="$<TARGET_FILE:vgyro-cli>")
add_dependencies(vgyro_record_faults_test vgyro-cli)
target_link_libraries(vgyro_record_faults_test PRIVATE util)
