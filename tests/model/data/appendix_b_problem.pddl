; Listing B.2 of the thesis (appendix B-2): example PDDL problem file - AUV Survey (partially: the thesis prints
; only some of the 1115 lines; the "et cetera" parts are left out here as there). Transcribed from the seed text with
; the text-extraction damage removed ("survey task" -> "survey_task", "(\text{sonar_range})" -> "(sonar_range)",
; "(area width)" -> "(area_width)", "time_{gps}" -> "time_gps", the closing parentheses the extraction lost).
(define (problem survey_task)
(:domain auv_survey)
(:objects
 start wp0 wp1 wp2 wp3 wp4 wp5 wp6 wp7 wp8 wp9 - waypoint
 r0 r1 c0 - area
)
(:init
 ; Initialize AUV location
  (auv_at start)
  (can_transit)
  ; Survey and transit connections (partially)
  (is_survey wp0 wp1) (is_survey wp1 wp0) ; et cetera
  (is_transit wp0 wp2) (is_transit wp2 wp0) ; et cetera
  (is_gps wp0 wp2) (is_gps wp2 wp0) (is_gps wp1 wp3) ; et cetera
  (is_revisit wp0 wp1 r0) (is_revisit wp1 wp0 r0) ; et cetera
  (is_comm start wp0 c0) (is_comm wp0 start c0) ; et cetera
  ; Planning variables
 (= (total_time) 0)          ; [s]
 (= (total_uncertainty) 0)   ; [m]
  (= (total_data) 0)         ; [byte]
  (= (total_width) 0)        ; [m]
  ; Survey functions
 (= (sonar_range) 100)       ; [m]
 (= (survey_speed) 1.2)      ; [m/s]
 (= (area_width) 310.79)     ; [m]
 (= (leg_length) 356.27)     ; [m]
  ; Communication functions
  (= (bit_rate c0) 10)       ; [byte/s]
 (= (survey_data) 31.08)     ; [byte]
 (= (data_threshold) 100)    ; [byte]
  ; Time for transit actions [s]
 (= (time_transit wp7 wp9) 37.34) (= (time_transit start wp1) 289.5)
 (= (time_transit start wp0) 47.22) ; et cetera
  ; Time for GPS actions [s]
 (= (time_gps wp9 wp7) 113.05) (= (time_gps wp0 start) 122.93)
 (= (time_gps start wp1) 303.79) ; et cetera
  ; Time for revisit actions [s]
 (= (time_revisit wp8 start r0) 90.35) (= (time_revisit wp4 wp8 r0)
  79.27) (= (time_revisit wp0 wp1 r0) 197.74); et cetera
  ; Time for communication actions [s]
 (= (time_comm wp2 wp0 c0) 217.24) (= (time_comm wp0 wp3 c0) 419.62)
 (= (time_comm wp3 wp0 c0) 419.62); et cetera
 ; Uncertainty growth of one survey leg
 (= (uncertainty_survey) 6.31)
 ; Uncertainty growth for transit actions [m]
 (= (uncertainty_transit wp9 wp7) 0.95)
 (= (uncertainty_transit start wp0) 1.2) ; et cetera
  ; Uncertainty growth for GPS actions [m]
 (= (uncertainty_gps wp9 wp7) 0.34)
 (= (uncertainty_gps start wp1) 1.36) ; et cetera
 ; Uncertainty growth for revisit actions [m]
 (= (uncertainty_revisit wp9 start r0) 0.82)
 (= (uncertainty_revisit wp0 wp1 r0) 3.68) ; et cetera
 ; Uncertainty growth for communiation actions [m]
 (= (uncertainty_comm wp1 wp0 c0) 11.01)
 (= (uncertainty_comm wp0 wp2 c0) 5.54); et cetera
)
(:goal (and
    ; Cover the entire area
   (>= (total_width) (area_width))
    ; Communicate all data
   (<= (total_data) 0)
  )
)
(:metric
  ; Minimize operation time
 minimize (total_time))
)
