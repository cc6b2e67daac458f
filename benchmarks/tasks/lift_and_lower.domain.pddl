; A two-action task for the end-to-end benchmarks: the wrist goes 5 cm up along a line
; (type I), then back to where it started with the hand's orientation held (type I), so
; that the CLI and HTTP figures measure the whole pipeline (start-up, symbolic planning,
; decomposition, QP, validation, the plan result) on a task that solves in seconds on every
; shipped arm.
(define (domain lift_and_lower)
  (:requirements :strips)
  (:predicates (hand-low) (hand-high) (done))

  (:action lift
    :parameters ()
    ;; @pc {Pw^p(linear, d=[0, 0, 1], S=0.05)}
    :precondition (hand-low)
    :effect (and (hand-high) (not (hand-low))))

  (:action lower
    :parameters ()
    ;; @pc {Pw^p(linear, d=[0, 0, -1], S=0.05)}
    :precondition (hand-high)
    :effect (and (hand-low) (done) (not (hand-high)))))
