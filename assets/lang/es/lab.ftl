# lab: es
# El laboratorio: lo que dice la barra superior sobre las ejecuciones, los archivos, las
# imágenes y los clips, y los errores que informa. Los detalles del núcleo (los errores de
# campo de una configuración, los motivos de una construcción) llegan como variables, en inglés.

## Las ejecuciones

lab-list-separator = {", "}
lab-restarted = reiniciado desde t = 0: { $reasons }
lab-restart-schema-version = cambió la versión del esquema
lab-restart-controllers = cambió el conjunto de controladores
lab-restart-script = cambió el script
lab-restart-arm = cambió el brazo
lab-restart-memberships = cambió el número de funciones de pertenencia
lab-restart-observer-inputs = cambiaron las entradas del observador
lab-restart-plant-mismatch = cambió la discrepancia de la planta
lab-restart-external-torque = cambió el par externo
lab-restart-trajectory = cambió la trayectoria
lab-restart-initial-state = cambió el estado inicial
lab-restart-simulation = cambiaron los ajustes de la simulación
lab-forked = bifurcado en t = { $time } s: se conserva el historial anterior
lab-follow-no-link = este brazo no tiene ningún eslabón con el que seguir un objetivo
lab-follow-on = modo seguimiento: arrastra el disco amarillo, o mantén W A S D (y Q E en 3D) con el foco en la vista; la herramienta va hacia allí
lab-copied-link = se copió un enlace con la configuración y los diseños fijados
lab-design-tuned = sintonizado { $number }
lab-design-before-tune = antes de la sintonización { $number }

## Archivos

lab-imported = se importó { $origin }
lab-opened-robot = se abrió el robot { $origin }
lab-opened-robot-locked = se abrió el robot { $origin }, con las articulaciones { $joints } fijas (arm.locked_joints)
lab-origin-pasted = el texto pegado
lab-origin-course = la configuración de la página del curso
lab-read-not-zip = no es un zip legible: { $error }
lab-read-zip-entry = { $path } en { $zip }: { $error }
lab-read-zip-no-robot = el zip no contiene ningún robot (.urdf)
lab-read-not-utf8 = el archivo no es texto UTF-8
lab-read-folder-no-robot = la carpeta no contiene ningún robot (.urdf) en su nivel superior
lab-pick-configuration = configuración de fuzzyarm o robot URDF
lab-pick-lesson = lección de fuzzyarm
lab-pick-log = registro grabado
lab-fetch-refused = el navegador rechazó la solicitud
lab-fetch-no-window = no hay ventana del navegador
lab-fetch-not-http = la respuesta no es una respuesta HTTP
lab-fetch-not-text = la respuesta no es texto

## La forma del robot

lab-shape-capsules =
    el robot se dibuja con cápsulas: { $count ->
        [one] de su única malla
       *[other] de sus { $count } mallas
    }, { $problems }. Arrastra los archivos a la aplicación (o un zip del URDF y sus mallas)
lab-shape-missing =
    { $count ->
        [one] falta { $count }
       *[other] faltan { $count }
    } ({ $files })
lab-shape-unreadable =
    { $count ->
        [one] { $count } ilegible
       *[other] { $count } ilegibles
    } ({ $files })
lab-shape-and = {" y "}
lab-shape-skipped = la forma del robot omite { $count } de sus elementos visuales: { $visuals }

## Imágenes y clips

lab-picture-target-window = ventana completa
lab-picture-target-views = brazo y gráficas
lab-picture-target-arm = vista del brazo
lab-picture-saved = se guardó { $file } ({ $width } x { $height } píxeles)
lab-picture-of-window = de la ventana
lab-picture-of-views = de las vistas
lab-picture-of-arm = del brazo
lab-picture-of-plot = de la gráfica { $plot }
lab-clip-saved =
    se guardó { $file }: { $frames ->
        [one] { $frames } fotograma
       *[other] { $frames } fotogramas
    }, { $details }
lab-clip-details = t = { $first } a { $last } s, { $size } píxeles, grabado en { $wall } s
lab-clip-saved-stopped = { $saved } (las ejecuciones se detuvieron en t = { $time } s: el clip termina ahí)
lab-recording-cancelled = grabación cancelada: no se guardó nada

## Errores

lab-problems =
    { $count ->
        [one] 1 problema
       *[other] { $count } problemas
    }
lab-error-rejected = { $origin } no se importó ({ $problems }); la configuración no cambió
lab-error-restore-url = no se pudo restaurar la configuración de la URL: { $error }
lab-error-restore = no se pudo restaurar { $origin }: { $error }
lab-error-read = no se pudo leer { $origin }: { $reason }
lab-error-build = no se pudieron construir las ejecuciones: { $error }
lab-error-preset-unknown = no hay ningún preajuste llamado '{ $name }'; los preajustes son: { $presets }
lab-error-preset-invalid = el preajuste '{ $name }' no es válido (un defecto de compilación): { $error }
lab-error-fork = no se bifurcó: { $error }
lab-error-fork-restart = no se bifurcó: una bifurcación conserva la estructura de las ejecuciones; { $reasons }, lo que requiere reiniciar desde t = 0
lab-error-fork-history = no se bifurcó: t = { $time } s está fuera del historial conservado ({ $from } a { $to } s)
lab-error-embed-unknown = #embed: vista desconocida '{ $name }'; las vistas son { $views }; se muestra la aplicación completa
lab-error-embed-empty = #embed: no se nombró ninguna vista; las vistas son { $views }; se muestra la aplicación completa
lab-error-lang = #lang={ $tag }: los idiomas son en, es y zh-CN; la página sigue en { $lang }
lab-error-sweep = no se cargó el ajuste del mapa: { $reason }
lab-error-start = { $window } no se inició: { $reason }
lab-error-awaiting-prediction = responde primero la pregunta de la lección: las ejecuciones esperan tu predicción
lab-error-download = la descarga falló: { $step }
lab-error-lesson-unknown = no hay ninguna lección llamada '{ $name }'; las lecciones son: { $lessons }
lab-error-lesson-invalid = la lección no es válida: { $errors }
lab-error-lesson-step = la lección '{ $name }' tiene los pasos 1 a { $steps }; no existe el paso { $step }
lab-error-lesson-bad-step = #lesson: el paso '{ $step }' no es un número de paso (1, 2, ...)
lab-error-lesson-rejected = la lección { $origin } no se abrió ({ $problems }); nada cambió
lab-error-lesson-fetch = no se pudo descargar la lección { $url }: { $reason }
lab-error-lesson-enter = lección '{ $name }', paso { $step }: { $text }
lab-error-picture-not-shown = no se tomó la imagen { $target }: no se muestra
lab-error-picture-encode = no se pudo codificar la imagen como PNG: { $error }
lab-error-picture-none = no se tomó la imagen { $target }: el renderizador no entregó ninguna; inténtalo de nuevo
lab-error-clip-seconds = no se puede grabar el clip: la duración en segundos debe estar en (0, { $longest }], se recibió { $got }
lab-error-clip-fps = no se puede grabar el clip: los fps deben ser 5, 10, 20, 25 o 50 (un fotograma de GIF dura un número entero de centésimas de segundo), se recibió { $got }
lab-error-clip-one-frame = no se puede grabar el clip: la duración debe ser de al menos un fotograma (1 / fps = { $frame } s), se recibió { $got }
lab-error-clip-nothing-shown = no se puede grabar el clip: no se muestra ni la vista del brazo ni ninguna gráfica
lab-error-clip-recording = se está grabando un clip: las ejecuciones esperan hasta que se guarde o se cancele
lab-error-clip-picture = no se puede grabar el clip: se está tomando una imagen; graba cuando se haya guardado
lab-error-clip-stopped = no se puede grabar el clip: todas las ejecuciones se detuvieron en t = { $time } s (mira la tabla de métricas); reinicia primero
lab-error-clip-moved = se detuvo el clip: las ejecuciones avanzaron fuera de la grabación; no se guardó nada
lab-error-clip-no-picture = se detuvo el clip: el renderizador no entregó imagen del fotograma { $frame } tras pedirla 6 veces; no se guardó nada
lab-error-clip-too-large = no se puede grabar el clip: { $width } x { $height } píxeles es más de lo que admite un GIF (65535 por lado)
lab-error-clip-encode = no se pudo codificar el clip como GIF: { $error }

## The core's messages (src/app/lang/messages.rs).
lab-problem-not-finite = debe ser un número finito, se recibió { $got }
lab-problem-range = debe estar en { $range }, se recibió { $got }
lab-problem-per-joint = debe tener { $joints } entradas (una por articulación), y tiene { $got }
lab-problem-span = debe ser [mínimo, máximo] con mínimo < máximo, se recibió [{ $low }, { $high }]
lab-error-arm = brazo: { $errors }
lab-diverged = divergió en t = { $time } s: { $reason }
lab-breach-torque = el par de la articulación { $joint } no es finito
lab-breach-mass-matrix = la matriz de masa de la planta no es definida positiva
lab-breach-position = la posición de la articulación { $joint } no es finita
lab-breach-velocity = la velocidad de la articulación { $joint } no es finita
lab-breach-velocity-bound = la velocidad de la articulación { $joint } es { $velocity } rad/s, más allá del límite de { $bound } rad/s (simulation.max_velocity)
lab-step-control-period = periodo de control
lab-step-beyond = { $name } = { $step } s supera el límite de estabilidad { $limit } s para el ritmo en lazo cerrado más rápido { $rate } 1/s (inercia mínima { $inertia } kg m^2): cabe esperar que la ejecución diverja
lab-step-near = { $name } = { $step } s está a menos del 20% del límite de estabilidad { $limit } s (ritmo más rápido { $rate } 1/s)
lab-chatter-note = sgn(s) exacto no tiene ritmo lineal; muestreado, produce chattering con una amplitud en s de aproximadamente K Ts / lambda_min(M) = { $amplitude } rad/s
