# teaching: es

## The lesson panel
teaching-no-lesson = No hay ninguna lección abierta: elige una en el menú Lecciones o añade &lesson=NAME al enlace ({ $names }).
teaching-step-of = Paso { $step } de { $count }: { $title }
teaching-previous = Anterior
teaching-next = Siguiente
teaching-reset-step = Reiniciar paso
teaching-reset-step-hover = de nuevo la configuración propia del paso, desde t = 0
teaching-close = Cerrar
teaching-rejected-fix = Corrige el archivo (fuzzyarm lesson check FILE muestra lo mismo) y vuelve a abrirlo.
teaching-dismiss = Descartar
teaching-look-at = Observa: { $views }
teaching-open-observer = Abrir «Dentro del observador»

## A step's goal
teaching-goal = Objetivo
teaching-condition-holds = se cumple
teaching-condition-fails = no se cumple
teaching-condition-waits = en espera
teaching-run-to-end = Ejecutar hasta el final
teaching-run-to-end-hover = simular hasta el final del horizonte tan rápido como pueda la máquina
teaching-show-me = Mostrar cómo
teaching-show-me-hover = reiniciar el paso con cambios que cumplan el objetivo
teaching-goal-met = Objetivo cumplido
teaching-goal-not-met = No cumplido (evaluado en t = { $at } s)
teaching-goal-waiting = Se evalúa en t = { $at } s (ahora { $now } s); los valores hasta ahora:

## A step's prediction
teaching-predict = Predicción
teaching-predict-waiting = Las ejecuciones esperan en t = 0 a tu respuesta.
teaching-predicted = Tu predicción: { $choice }.
teaching-predict-measured-at = Se mide en t = { $at } s (ahora { $now } s).
teaching-run-to-answer = Ejecutar hasta la respuesta
teaching-predict-not-measured = No medido: { $problem }
teaching-predict-right = Correcto.
teaching-predict-measured = Medido: { $answer }.
teaching-predict-commit = Predecir
teaching-direction-larger = mayor
teaching-direction-smaller = menor
teaching-direction-same = aproximadamente igual

## The Lessons menu
teaching-menu-loading = en camino desde el sitio
teaching-menu-broken = esta lección no supera la comprobación: ábrela para ver por qué

## Recording a lesson
teaching-record-intro = Prepara la aplicación tal como debe empezar la lección y comienza a grabar. Cada paso guarda la configuración cambiada desde el paso anterior, las vistas mostradas, un texto y, opcionalmente, un objetivo.
teaching-record-start = Empezar a grabar aquí
teaching-record-lesson-title = título de la lección
teaching-record-summary = resumen
teaching-record-steps =
    { $count ->
        [one] { $count } paso grabado
       *[other] { $count } pasos grabados
    }
teaching-record-remove-last = Quitar el último
teaching-record-solution-intro = Ahora cambia la configuración hasta que cumpla el objetivo y grábala: es lo que aplica «Mostrar cómo».
teaching-record-solution = Grabar la solución
teaching-record-solution-done = solución grabada
teaching-record-step-done = paso grabado
teaching-record-export = Exportar lección (JSON)
teaching-record-discard = Descartar
teaching-record-step-heading = Paso { $step }
teaching-record-title = título
teaching-record-text-hint = lo que el paso pide a la clase que observe o haga
teaching-record-no-changes = no ha cambiado ninguna configuración desde el paso anterior
teaching-record-keeps = guarda: { $changes }
teaching-record-highlight = resaltar:
teaching-record-goal = un objetivo sobre una métrica en vivo
teaching-record-threshold-hover = el umbral; escríbelo
teaching-record-goal-text-label = texto del objetivo
teaching-record-goal-text = Consigue que { $metric } de { $controller } sea { $comparison } { $threshold }.
teaching-record-solution-first = graba primero la solución del último paso
teaching-record-needs-text = el paso necesita un título y un texto
teaching-record-no-step = no hay ningún paso grabado
teaching-record-solution-empty = cambia la configuración para que cumpla el objetivo y después grábala
teaching-record-no-goal = el último paso no tiene objetivo

## The course page (#lms-origin=)
teaching-course-bad-origin = #lms-origin={ $origin }: no es un origen (http:// o https://, un host y como mucho un puerto); la página no informa a ninguna página de curso
teaching-course-unread-origin = #lms-origin={ $origin }: no es un origen que el navegador pueda leer
teaching-course-no-window = no hay ventana
teaching-course-no-parent = no hay ventana padre
teaching-course-no-frame = #lms-origin={ $origin }: la página no está dentro de un marco, así que ninguna página de curso la oye
teaching-course-unheard = no se puede escuchar a la página del curso: { $error }
