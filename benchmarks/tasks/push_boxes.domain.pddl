; The family of tasks of the scaling benchmark (box_scaling.py): n posts standing on a table in
; front of Centauro, each to be pushed 3 cm forwards. Per post, four actions: the hand to
; 10 cm above the place behind the post, fingers down and the palm forwards (type II), down
; along a vertical line (type I), the push along a straight horizontal line with the wrist's
; orientation and the swivel angle held (type I, as push_box's A7), and up again (type I).
; The layout (box_scaling.py) keeps every push clear of every other post in any order, so a
; plan is 4n actions and never replans: what grows is the number of actions.
; The resolver's names are push_box's: side(?b, d), hand.depth, hand.length.
(define (domain push_boxes)
  (:requirements :strips :typing :negative-preconditions)
  (:types box)
  (:predicates
    (hand-up)
    (above ?b - box)
    (ready-to-push ?b - box)
    (pushed ?b - box))

  ; above the place behind the post: the palm 1 cm behind it and 13 cm above its middle
  (:action approach
    :parameters (?b - box)
    ;; @gc {Pw Ow^g(
    ;;        Pw=side(?b, [-1, 0, 0]) - (hand.depth + 0.01) * [1, 0, 0]
    ;;           + (hand.length + 0.13) * [0, 0, 1],
    ;;        Ow=(f=[0, 0, -1], p=[1, 0, 0]))}
    :precondition (and (hand-up) (not (pushed ?b)))
    :effect (and (not (hand-up)) (above ?b)))

  ; down 10 cm behind the post
  (:action lower
    :parameters (?b - box)
    ;; @pc {Pw^p(linear, d=[0, 0, -1], S=0.10)}
    :precondition (above ?b)
    :effect (and (not (above ?b)) (ready-to-push ?b)))

  ; push it 3 cm forwards along a straight line, O_w and theta_sw held
  (:action push
    :parameters (?b - box)
    ;; @pc {Pw Ow theta_sw^p(Pw=(linear, d=[1, 0, 0], S=0.03), Ow=void, theta_sw=void)}
    ;; @carries ?b
    :precondition (ready-to-push ?b)
    :effect (and (not (ready-to-push ?b)) (pushed ?b)))

  ; up 10 cm, clear of the posts
  (:action lift
    :parameters (?b - box)
    ;; @pc {Pw^p(linear, d=[0, 0, 1], S=0.10)}
    :precondition (pushed ?b)
    :effect (hand-up))
)
